#include "sweep/sweep_runner.hpp"

#include "errors.hpp"
#include "loop/interruption.hpp"
#include "loop/run_folder.hpp"
#include "loop/runner.hpp"
#include "output/atomic_file.hpp"
#include "output/run_log.hpp"
#include "scene/input_json.hpp"
#include "scene/plain_name.hpp"

namespace swell {

namespace fs = std::filesystem;

namespace {

// The resolved scene a member folder holds, or null when it holds none.
Json folder_scene(const fs::path& folder) {
    const std::optional<std::string> text = read_whole_file(folder / run_folder::resolved_scene);
    if (!text)
        return Json();
    Json scene;
    if (read_input_json(*text, scene))  // not what a run writes: unlike any member's scene
        return Json(Json::value_t::discarded);
    return scene;
}

Json overrides_json(const SweepMember& m) {
    Json set = Json::object();
    for (const auto& o : m.overrides)
        set[o.pointer] = o.value;
    return set;
}

}  // namespace

SweepResult run_sweep(const SweepSpec& spec, const SweepOptions& options) {
    SweepResult result;
    result.folder = options.out.empty()
                        ? fs::path("runs") / plain_name_from(spec.file.stem().string(), "sweep")
                        : options.out;

    if (!spec.from.empty() && !fs::is_regular_file(spec.from))
        throw InputError(spec.file.string() + ": /from: cannot read the checkpoint " +
                         spec.from.string() + ": no such file");
    // Every member's scene first: a typo in the last member is found before
    // the first has run for hours.
    std::vector<Json> resolved;
    for (const auto& m : spec.members) {
        try {
            resolved.push_back(load_scene(spec.scene.string(), m.overrides).resolved);
        } catch (const InputError& e) {
            throw InputError(m.place + " (member '" + m.name + "'): " + e.what());
        }
    }
    // And every folder already there: it must hold a run of its member's scene.
    for (std::size_t k = 0; k < spec.members.size(); ++k) {
        const fs::path folder = result.folder / spec.members[k].name;
        const Json there = folder_scene(folder);
        if (!there.is_null() && there != resolved[k])
            throw InputError(
                "sweep folder " + folder.string() +
                " holds a run of another scene: " + (folder / run_folder::resolved_scene).string() +
                " differs from member '" + spec.members[k].name + "' of " + spec.file.string() +
                " (was the sweep file changed?); expected the same scene, remove the "
                "folder or choose another --out");
        (void)run_folder::run_status(folder);  // a damaged summary is refused now, not halfway
    }

    std::error_code ec;
    fs::create_directories(result.folder, ec);
    if (ec)
        throw InputError("cannot create sweep folder " + result.folder.string() + ": " +
                         ec.message());
    auto log = make_run_log("sweep", result.folder / "sweep_log.txt", "sweep: ", /*append=*/true,
                            options.quiet);
    log->info("sweep {} over {}: {} members into {}", spec.file.string(), spec.scene.string(),
              spec.members.size(), result.folder.string());

    Json index = {{"sweep", fs::absolute(spec.file).string()},
                  {"scene", fs::absolute(spec.scene).string()},
                  {"members", Json::array()}};
    for (const auto& m : spec.members)
        index["members"].push_back({{"name", m.name}, {"set", overrides_json(m)}});
    auto write_index = [&] {
        for (std::size_t k = 0; k < spec.members.size(); ++k) {
            const auto s = run_folder::run_status(result.folder / spec.members[k].name);
            index["members"][k]["status"] = s ? *s : "not run";
        }
        write_file_atomically(result.folder / "sweep.json", index.dump(2) + "\n");
    };

    for (std::size_t k = 0; k < spec.members.size() && result.interrupted_by == 0; ++k) {
        const SweepMember& m = spec.members[k];
        const fs::path folder = result.folder / m.name;
        const auto status = run_folder::run_status(folder);
        if (status == "finished" || status == "failed") {
            log->info("member '{}' ({}/{}): {} before, skipped", m.name, k + 1, spec.members.size(),
                      *status);
            ++result.skipped;
            if (status == "failed")
                ++result.failed;
            continue;
        }
        // A signal between members (it came as the last one was finishing).
        if ((result.interrupted_by = interrupt_signal()) != 0)
            break;
        RunOptions run;
        run.out = folder;
        run.strict = options.strict;
        run.quiet = options.quiet;
        run.resume = !run_folder::rolling_checkpoints(folder).empty();
        if (!run.resume)
            run.from = spec.from;
        log->info("member '{}' ({}/{}): {}", m.name, k + 1, spec.members.size(),
                  run.resume ? "resuming its run" : "running");
        try {
            LoadedScene scene = run.resume
                                    ? load_scene((folder / run_folder::resolved_scene).string())
                                    : load_scene(spec.scene.string(), m.overrides);
            const RunResult r = run_scene(scene, run);
            result.interrupted_by = r.interrupted_by;
            ++(run.resume ? result.resumed : result.ran);
        } catch (const RunError& e) {
            log->error("member '{}' failed: {}", m.name, e.what());
            ++result.failed;
        }
        write_index();
    }
    write_index();
    if (result.interrupted_by != 0)
        log->warn("interrupted by {}: continue with the same 'swell sweep' command",
                  signal_name(result.interrupted_by));
    else
        log->info("done: {} ran, {} resumed, {} skipped, {} failed", result.ran, result.resumed,
                  result.skipped, result.failed);
    return result;
}

}  // namespace swell
