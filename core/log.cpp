#include "core/log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

namespace lwrl {

spdlog::logger& log() {
  static std::shared_ptr<spdlog::logger> logger = [] {
    auto l = spdlog::stderr_color_mt("lwrl");
    l->set_pattern("[%H:%M:%S] %^%l%$ %v");
    return l;
  }();
  return *logger;
}

void set_log_level(const std::string& level) {
  log().set_level(spdlog::level::from_str(level));
}

void log_to_file(const std::string& path) {
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path, false);
  sink->set_pattern("[%Y-%m-%d %H:%M:%S] %l %v");
  auto& sinks = log().sinks();
  for (auto it = sinks.begin(); it != sinks.end();)
    it = std::dynamic_pointer_cast<spdlog::sinks::basic_file_sink_mt>(*it) ? sinks.erase(it) : it + 1;
  sinks.push_back(sink);
}

}  // namespace lwrl
