#include "core/dist/thread_world.hpp"

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

namespace lwrl::dist {

namespace {

// Thrown in the ranks that wait while another rank fails; run() reports the first failure.
struct RankFailed {};

enum class Op {
  sum_float,
  sum_double,
  broadcast_float,
  broadcast_bytes,
  allgather,
  allgatherv,
  barrier
};

const char* op_name(Op op) {
  switch (op) {
    case Op::sum_float:
      return "allreduce_sum(float)";
    case Op::sum_double:
      return "allreduce_sum(double)";
    case Op::broadcast_float:
      return "broadcast(float)";
    case Op::broadcast_bytes:
      return "broadcast(bytes)";
    case Op::allgather:
      return "allgather";
    case Op::allgatherv:
      return "allgatherv";
    case Op::barrier:
      return "barrier";
  }
  return "?";
}

// One rank's part in a collective: its buffer (in place) or its input and its output.
struct Part {
  void* data = nullptr;
  std::size_t n = 0;
  int root = 0;
  const double* in = nullptr;
  std::vector<double>* out = nullptr;
};

class World;

class RankCommunicator final : public Communicator {
 public:
  RankCommunicator(World& w, int rank) : world_(&w), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override;
  void allreduce_sum(span<float> x) override { enter(Op::sum_float, {x.data(), x.size()}); }
  void allreduce_sum(span<double> x) override { enter(Op::sum_double, {x.data(), x.size()}); }
  void broadcast(span<float> x, int root) override {
    enter(Op::broadcast_float, {x.data(), x.size(), root});
  }
  void broadcast(std::string& bytes, int root) override {
    enter(Op::broadcast_bytes, {&bytes, 0, root});
  }
  std::vector<double> allgather(double x) override {
    std::vector<double> out;
    enter(Op::allgather, {nullptr, 1, 0, &x, &out});
    return out;
  }
  std::vector<double> allgatherv(span<const double> x) override {
    std::vector<double> out;
    enter(Op::allgatherv, {nullptr, x.size(), 0, x.data(), &out});
    return out;
  }
  void barrier() override { enter(Op::barrier, {}); }
  [[noreturn]] void abort(const std::string& message, int code) override {
    throw std::runtime_error("rank " + std::to_string(rank_) + " aborted (code " +
                             std::to_string(code) + "): " + message);
  }

 private:
  void enter(Op op, Part part);
  World* world_;
  int rank_;
};

class World {
 public:
  World(int ranks, bool concurrent)
      : parts_(static_cast<std::size_t>(ranks)), concurrent_(concurrent) {
    for (int r = 0; r < ranks; ++r) comms_.push_back(std::make_unique<RankCommunicator>(*this, r));
  }
  int size() const { return static_cast<int>(comms_.size()); }

  void run(const std::function<void(Communicator&)>& rank_main) {
    std::vector<std::thread> threads;
    for (int r = 0; r < size(); ++r)
      threads.emplace_back([this, r, &rank_main] { rank_thread(r, rank_main); });
    for (auto& t : threads) t.join();
    if (first_error_) std::rethrow_exception(first_error_);
  }

  // Called by rank r with the lock free; returns when the collective is complete and it is
  // r's turn again.
  void collective(int r, Op op, const Part& part) {
    std::unique_lock<std::mutex> lock(m_);
    if (failed_) throw RankFailed{};
    if (finished_ > 0)
      fail_locked("rank " + std::to_string(r) + " entered " + op_name(op) + " after rank " +
                  std::to_string(first_finished_) + " returned");
    const std::string first = "rank " + std::to_string(first_);
    if (arrived_ == 0) {
      op_ = op;
      first_ = r;
    } else if (op != op_) {
      fail_locked("rank " + std::to_string(r) + " entered " + op_name(op) + " while " + first +
                  " is in " + op_name(op_));
    } else if (sized(op) && part.n != parts_[first_].n) {
      fail_locked("rank " + std::to_string(r) + " passed " + std::to_string(part.n) +
                  " elements to " + op_name(op) + ", " + first + " passed " +
                  std::to_string(parts_[first_].n));
    } else if (rooted(op) && part.root != parts_[first_].root) {
      fail_locked("rank " + std::to_string(r) + " broadcasts from rank " +
                  std::to_string(part.root) + ", " + first + " from rank " +
                  std::to_string(parts_[first_].root));
    }
    if (rooted(op) && (part.root < 0 || part.root >= size()))
      fail_locked(std::string(op_name(op)) + " from rank " + std::to_string(part.root) + " of " +
                  std::to_string(size()));
    parts_[static_cast<std::size_t>(r)] = part;
    const uint64_t generation = generation_;
    if (++arrived_ == size()) {
      try {
        complete();
      } catch (...) {
        fail_locked(std::current_exception());
      }
      arrived_ = 0;
      ++generation_;
      turn_ = 0;
    } else {
      turn_ = r + 1;
    }
    cv_.notify_all();
    cv_.wait(lock, [&] {
      return failed_ || (generation_ != generation && (concurrent_ || turn_ == r));
    });
    if (failed_) throw RankFailed{};
  }

 private:
  static bool sized(Op op) {
    return op == Op::sum_float || op == Op::sum_double || op == Op::broadcast_float;
  }
  static bool rooted(Op op) { return op == Op::broadcast_float || op == Op::broadcast_bytes; }

  void rank_thread(int r, const std::function<void(Communicator&)>& rank_main) {
    {
      std::unique_lock<std::mutex> lock(m_);
      cv_.wait(lock, [&] { return failed_ || concurrent_ || turn_ == r; });
      if (failed_) return;
    }
    try {
      rank_main(*comms_[static_cast<std::size_t>(r)]);
      finish(r);
    } catch (const RankFailed&) {
    } catch (...) {
      std::lock_guard<std::mutex> lock(m_);
      if (!failed_) fail_now(std::current_exception());
    }
  }

  void finish(int r) {
    std::lock_guard<std::mutex> lock(m_);
    if (finished_++ == 0) first_finished_ = r;
    if (arrived_ > 0 && !failed_)
      fail_now(std::make_exception_ptr(std::runtime_error(
          "rank " + std::to_string(r) + " returned while rank " + std::to_string(first_) +
          " waits in " + op_name(op_))));
    turn_ = r + 1;
    cv_.notify_all();
  }

  // Reduces in rank order and hands every rank the result.
  template <class T>
  void sum() {
    const std::size_t n = parts_[0].n;
    std::vector<T> acc(static_cast<const T*>(parts_[0].data),
                       static_cast<const T*>(parts_[0].data) + n);
    for (std::size_t k = 1; k < parts_.size(); ++k) {
      const T* x = static_cast<const T*>(parts_[k].data);
      for (std::size_t i = 0; i < n; ++i) acc[i] += x[i];
    }
    for (const Part& p : parts_) std::copy(acc.begin(), acc.end(), static_cast<T*>(p.data));
  }

  void complete() {
    const Part& root = parts_[static_cast<std::size_t>(parts_[0].root)];
    switch (op_) {
      case Op::sum_float:
        return sum<float>();
      case Op::sum_double:
        return sum<double>();
      case Op::broadcast_float:
        for (const Part& p : parts_)
          if (p.data != root.data)
            std::copy(static_cast<const float*>(root.data),
                      static_cast<const float*>(root.data) + root.n, static_cast<float*>(p.data));
        return;
      case Op::broadcast_bytes:
        for (const Part& p : parts_)
          if (p.data != root.data)
            *static_cast<std::string*>(p.data) = *static_cast<const std::string*>(root.data);
        return;
      case Op::allgather:
      case Op::allgatherv: {
        std::vector<double> all;
        for (const Part& p : parts_) all.insert(all.end(), p.in, p.in + p.n);
        for (const Part& p : parts_) *p.out = all;
        return;
      }
      case Op::barrier:
        return;
    }
  }

  [[noreturn]] void fail_locked(const std::string& message) {
    fail_locked(std::make_exception_ptr(std::runtime_error("ThreadWorld: " + message)));
  }
  [[noreturn]] void fail_locked(std::exception_ptr e) {
    fail_now(std::move(e));
    throw RankFailed{};
  }
  void fail_now(std::exception_ptr e) {
    if (!first_error_) first_error_ = std::move(e);
    failed_ = true;
    cv_.notify_all();
  }

  std::vector<std::unique_ptr<RankCommunicator>> comms_;
  std::vector<Part> parts_;
  std::mutex m_;
  std::condition_variable cv_;
  bool concurrent_;  // ranks run side by side (no turns)
  int turn_ = 0;     // the rank that may run (turn-taking schedule)
  int arrived_ = 0;  // ranks in the current collective
  int first_ = 0;    // the rank that entered it first
  Op op_ = Op::barrier;
  uint64_t generation_ = 0;  // collectives completed
  int finished_ = 0, first_finished_ = -1;
  bool failed_ = false;
  std::exception_ptr first_error_;
};

int RankCommunicator::size() const { return world_->size(); }
void RankCommunicator::enter(Op op, Part part) { world_->collective(rank_, op, part); }

}  // namespace

void ThreadWorld::run(int ranks, const std::function<void(Communicator&)>& rank_main,
                      Schedule schedule) {
  if (ranks < 1) throw std::invalid_argument("ThreadWorld: expected at least 1 rank");
  World w(ranks, schedule == Schedule::concurrent);
  w.run(rank_main);
}

}  // namespace lwrl::dist
