#include "output/run_log.hpp"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/sinks/stdout_color_sinks.h>

namespace swell {

std::shared_ptr<spdlog::logger> make_run_log(const std::string& name,
                                             const std::filesystem::path& file,
                                             const std::string& console_prefix, bool append,
                                             bool quiet) {
    auto console = std::make_shared<spdlog::sinks::stderr_color_sink_mt>();
    console->set_pattern("%^%l%$: " + console_prefix + "%v");
    if (quiet)
        console->set_level(spdlog::level::warn);
    auto to_file =
        std::make_shared<spdlog::sinks::basic_file_sink_mt>(file.string(), /*truncate=*/!append);
    to_file->set_pattern("[%Y-%m-%d %H:%M:%S.%e] %l: %v");
    auto logger = std::make_shared<spdlog::logger>(name, spdlog::sinks_init_list{console, to_file});
    logger->set_level(spdlog::level::info);
    logger->flush_on(spdlog::level::info);
    return logger;
}

}  // namespace swell
