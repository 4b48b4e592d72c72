#pragma once
// Logging through spdlog: one named logger "lwrl", to stderr, optionally also to a file.
#include <spdlog/spdlog.h>

#include <string>

namespace lwrl {

spdlog::logger& log();
// Sets the level ("trace", "debug", "info", "warn", "error", "off").
void set_log_level(const std::string& level);
// Logs to this file too (e.g. runs/<exp>/<seed>/train.log), instead of an earlier one.
void log_to_file(const std::string& path);

}  // namespace lwrl
