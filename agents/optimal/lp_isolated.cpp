#include "agents/optimal/lp_isolated.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <chrono>
#include <cstdlib>
#include <cstring>

#include "agents/optimal/clp_detail.hpp"
#include "core/log.hpp"

namespace lwrl {
namespace {

// The child: solve, then one 'S' record (objective, iterations, seconds, x, the basis when
// there is one) or one 'E' record
// (the error text). Never returns.
[[noreturn]] void child(int fd, const LinearProgram& lp, const std::string& what,
                        const LpSolveOptions& options) {
  prctl(PR_SET_PDEATHSIG, SIGKILL);  // dies with the thread that forked it
  // CLP's own printf lines (the barrier's Cholesky size) would interleave with the parent's
  // output: the child's stdout goes nowhere; its messages reach the parent through the pipe.
  if (const int null = ::open("/dev/null", O_WRONLY); null >= 0) ::dup2(null, STDOUT_FILENO);
  // Test hook (tests/agents/optimal): a solver that aborts, as CLP does on a failed assertion.
  if (const char* t = std::getenv("LWRL_LP_CHILD_ABORT"); t && std::string(t) == "1") std::abort();
  int code = 0;
  try {
    const LpSolution s = detail::solve_lp_to_fd(lp, what, options, options.progress ? fd : -1);
    std::string out;
    auto put = [&out](const void* p, std::size_t n) {
      out.append(static_cast<const char*>(p), n);
    };
    const int32_t it = s.iterations;
    put(&s.objective, sizeof s.objective);
    put(&it, sizeof it);
    put(&s.seconds, sizeof s.seconds);
    put(s.x.data(), s.x.size() * sizeof(double));
    put(s.basis.data(), s.basis.size());
    if (!detail::write_record(fd, 'S', out.data(), out.size())) code = 3;
  } catch (const std::exception& e) {
    detail::write_record(fd, 'E', e.what(), std::strlen(e.what()));
    code = 2;
  } catch (...) {
    code = 4;
  }
  ::close(fd);
  _exit(code);
}

std::string signal_name(int sig) {
  if (sig == SIGABRT) return "SIGABRT (an assertion or abort inside the LP solver)";
  if (sig == SIGSEGV) return "SIGSEGV (a crash inside the LP solver)";
  if (sig == SIGKILL) return "SIGKILL (killed, e.g. out of memory)";
  return "signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
}

}  // namespace

LpSolution solve_lp_isolated(const LinearProgram& lp, const std::string& what,
                             const LpSolveOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  int fds[2];
  if (::pipe(fds) != 0)
    throw LpFailure(what + ": could not create a pipe for the LP solve: " + strerror(errno));
  // Nothing buffered in this process's streams may be copied into the child (and written twice).
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    throw LpFailure(what + ": could not fork the LP solve: " + strerror(errno));
  }
  if (pid == 0) {
    ::close(fds[0]);
    child(fds[1], lp, what, options);
  }
  ::close(fds[1]);
  const int fd = fds[0];
  std::string buf;
  char type = 0;
  std::string payload, error, last_progress;
  bool solved = false, failed_record = false;
  std::string stop;  // why the parent stopped the child
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  double next_progress = options.progress_every_s;
  // Parses whole records out of buf.
  auto take_records = [&] {
    for (;;) {
      if (buf.size() < 9) return;
      uint64_t n = 0;
      std::memcpy(&n, buf.data() + 1, sizeof n);
      if (buf.size() < 9 + n) return;
      type = buf[0];
      payload.assign(buf, 9, n);
      buf.erase(0, 9 + n);
      if (type == 'P') {
        while (!payload.empty() && (payload.back() == '\n' || payload.back() == ' '))
          payload.pop_back();
        last_progress = payload;
      } else if (type == 'S') {
        solved = true;
        error.swap(payload);  // keep the bytes
      } else if (type == 'E') {
        failed_record = true;
        error = payload;
      }
    }
  };
  char chunk[1 << 16];
  for (;;) {
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, 250);
    if (ready < 0 && errno != EINTR) {
      stop = std::string("poll failed: ") + strerror(errno);
      break;
    }
    if (ready > 0) {
      const ssize_t got = ::read(fd, chunk, sizeof chunk);
      if (got < 0 && errno == EINTR) continue;
      if (got <= 0) break;  // EOF: the child is done (or dead)
      buf.append(chunk, static_cast<std::size_t>(got));
      take_records();
    }
    const double t = elapsed();
    if (options.cancel && options.cancel->load()) {
      stop = "cancelled after " + std::to_string(static_cast<int>(t)) + " s";
      break;
    }
    if (options.time_budget_s > 0 && t > options.time_budget_s) {
      stop = "ran past its time budget of " + std::to_string(static_cast<int>(options.time_budget_s)) +
             " s";
      break;
    }
    if (options.progress && t >= next_progress) {
      log().info("{}: solving ({}), {:.0f} s{}", what, options.method, t,
                 last_progress.empty() ? "" : ": " + last_progress);
      next_progress += options.progress_every_s;
    }
  }
  if (!stop.empty()) ::kill(pid, SIGKILL);
  ::close(fd);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (!stop.empty()) throw LpFailure(what + ": the LP solve " + stop);
  if (WIFSIGNALED(status))
    throw LpFailure(what + ": the LP solver died of " + signal_name(WTERMSIG(status)) +
                    " after " + std::to_string(static_cast<int>(elapsed())) + " s");
  if (failed_record) throw LpFailure(error);
  if (!solved)
    throw LpFailure(what + ": the LP solver ended (exit status " +
                    std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) +
                    ") without a solution");
  const std::string& bytes = error;
  const std::size_t head = sizeof(double) + sizeof(int32_t) + sizeof(double);
  const std::size_t solution = head + lp.num_cols() * sizeof(double);
  const std::size_t basis = lp.num_cols() + lp.num_rows();
  if (bytes.size() != solution && bytes.size() != solution + basis)
    throw LpFailure(what + ": the LP solver sent a solution of the wrong size");
  LpSolution s;
  int32_t it = 0;
  std::memcpy(&s.objective, bytes.data(), sizeof(double));
  std::memcpy(&it, bytes.data() + sizeof(double), sizeof it);
  s.iterations = it;
  s.x.resize(lp.num_cols());
  std::memcpy(s.x.data(), bytes.data() + head, lp.num_cols() * sizeof(double));
  if (bytes.size() > solution) s.basis.assign(bytes.begin() + solution, bytes.end());
  s.seconds = elapsed();
  return s;
}

}  // namespace lwrl
