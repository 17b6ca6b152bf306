#include "run/run_folder.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <string_view>

#include <nlohmann/json.hpp>

#include "errors.hpp"
#include "json/input_json.hpp"
#include "output/atomic_file.hpp"

namespace swell::run_folder {

namespace fs = std::filesystem;

namespace {

constexpr std::string_view rolling_prefix = "rolling_";
constexpr std::string_view checkpoint_suffix = ".checkpoint";

// The step in a rolling checkpoint's name, or -1 for any other name.
std::int64_t step_of(const std::string& name) {
    if (name.size() <= rolling_prefix.size() + checkpoint_suffix.size() ||
        name.compare(0, rolling_prefix.size(), rolling_prefix) != 0 ||
        name.compare(name.size() - checkpoint_suffix.size(), checkpoint_suffix.size(),
                     checkpoint_suffix) != 0)
        return -1;
    const char* first = name.data() + rolling_prefix.size();
    const char* last = name.data() + name.size() - checkpoint_suffix.size();
    std::int64_t step = -1;
    const auto [end, error] = std::from_chars(first, last, step);
    return error == std::errc() && end == last ? step : -1;
}

}  // namespace

fs::path rolling_checkpoint(const fs::path& folder, std::int64_t step) {
    char name[64];
    std::snprintf(name, sizeof name, "rolling_%09lld.checkpoint", static_cast<long long>(step));
    return folder / name;
}

std::vector<RollingCheckpoint> rolling_checkpoints(const fs::path& folder) {
    std::vector<RollingCheckpoint> found;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
        const std::int64_t step = step_of(entry.path().filename().string());
        if (step >= 0 && entry.is_regular_file(ec))
            found.push_back({step, entry.path()});
    }
    std::sort(found.begin(), found.end(),
              [](const auto& a, const auto& b) { return a.step < b.step; });
    return found;
}

void keep_newest_rolling_checkpoints(const fs::path& folder, std::size_t keep) {
    const auto all = rolling_checkpoints(folder);
    for (std::size_t k = 0; k + keep < all.size(); ++k) {
        std::error_code ec;  // one already gone is what we wanted
        fs::remove(all[k].file, ec);
    }
}

void remove_rolling_checkpoints_after(const fs::path& folder, std::int64_t step) {
    for (const auto& c : rolling_checkpoints(folder))
        if (c.step > step) {
            std::error_code ec;
            fs::remove(c.file, ec);
        }
}

void remove_rolling_checkpoints(const fs::path& folder) {
    keep_newest_rolling_checkpoints(folder, 0);
}

void remove_unfinished_writes(const fs::path& folder) {
    for (const fs::path& dir : {folder, folder / "frames"}) {
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(dir, ec))
            if (entry.path().extension() == ".tmp") {
                std::error_code ignored;
                fs::remove(entry.path(), ignored);
            }
    }
}

std::optional<std::string> run_status(const fs::path& folder) {
    const fs::path file = folder / summary;
    const std::optional<std::string> text = read_whole_file(file);
    if (!text)
        return std::nullopt;
    nlohmann::json j;
    if (const auto fault = read_input_json(*text, j))
        throw InputError(file.string() + ": expected the JSON summary a run writes, found " +
                         (fault->kind == JsonFault::Kind::syntax
                              ? std::string("text that is not JSON")
                              : fault->describe()));
    if (!j.is_object() || !j.contains("status") || !j["status"].is_string())
        throw InputError(file.string() +
                         ": expected a JSON object with a string \"status\", found " +
                         (j.is_object() ? std::string("none") : std::string(j.type_name())));
    return j["status"].get<std::string>();
}

fs::path resumable_scene(const fs::path& folder) {
    std::error_code ec;
    if (!fs::is_directory(folder, ec))
        throw InputError("cannot resume " + folder.string() +
                         ": expected a run folder, found no folder");
    const fs::path scene = folder / resolved_scene;
    if (!fs::is_regular_file(scene, ec))
        throw InputError("cannot resume " + folder.string() + ": expected " + scene.string() +
                         " (the scene every run writes first), found no such file");
    if (const auto s = run_status(folder); s == "finished")
        throw InputError("cannot resume " + folder.string() + ": " + (folder / summary).string() +
                         " says the run finished; expected an interrupted run (status "
                         "\"interrupted\", or no summary)");
    if (rolling_checkpoints(folder).empty())
        throw InputError("cannot resume " + folder.string() +
                         ": expected a rolling checkpoint (rolling_STEP.checkpoint: written at an "
                         "interruption, or every /output/checkpoint_every_steps or "
                         "_every_seconds), found none");
    return scene;
}

ResumePoint newest_resume_point(const fs::path& folder) {
    ResumePoint point;
    auto all = rolling_checkpoints(folder);
    for (auto it = all.rbegin(); it != all.rend(); ++it) {
        try {
            point.contents = read_checkpoint_file(it->file);
            if (!point.contents.header.contains("run"))
                throw InputError("checkpoint " + it->file.string() +
                                 ": expected a run record (the \"run\" section a rolling "
                                 "checkpoint carries), found none");
            point.checkpoint = *it;
            return point;
        } catch (const InputError& e) {
            point.skipped.push_back(e.what());
        }
    }
    std::string why;
    for (const auto& s : point.skipped)
        why += "; " + s;
    throw InputError("cannot resume " + folder.string() +
                     ": no rolling checkpoint reads back whole" + why);
}

}  // namespace swell::run_folder
