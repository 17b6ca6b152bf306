// The `swell` command line. Exit codes: 0 ok, 1 the run failed, 2 bad input
// (scene, command line or a plugin the scene needs), 3 interrupted by SIGINT
// or SIGTERM with a checkpoint written. See `swell --help`.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "errors.hpp"
#include "loop/bench.hpp"
#include "loop/interruption.hpp"
#include "loop/run_folder.hpp"
#include "loop/runner.hpp"
#include "loop/simulation.hpp"
#include "plugin/closest_match.hpp"
#include "plugin/plugin_registry.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_reference.hpp"
#include "sweep/sweep_runner.hpp"
#include "swell/version.hpp"

namespace {

constexpr const char* usage = R"(usage: swell COMMAND [ARGS]

commands:
  run SCENE [--set /pointer=value ...] [--out DIR] [--from CHECKPOINT] [--strict] [--quiet]
        run a scene; the run folder (default runs/<name>) gets the resolved
        scene, log.txt, series.csv, summary.json, ParaView frames and
        final.checkpoint; --from continues from a checkpoint's state with this
        scene's models and end time (e.g. a sweep from one relaxed state)
  run --resume DIR [--strict] [--quiet]
        continue the interrupted run in DIR from its newest rolling checkpoint
        with the scene it saved (DIR/scene.resolved.json); its series files
        are cut back to the checkpoint and appended to, so they end up as an
        uninterrupted run's
  sweep SWEEP [--out DIR] [--strict] [--quiet]
        run each member of a sweep file (a base scene and sets of --set
        overrides, or a grid of values) in DIR/<member> (default
        runs/<sweep name>); run again, it skips finished members and resumes
        an interrupted one
  bench SCENE [--steps N] [--warmup N] [--from CHECKPOINT] [--set ...] [--json]
        time N steps (default 50, after 5 unmeasured) without output: points,
        particle-steps and neighbour interactions per second, the share of
        each phase; --json prints one JSON object instead of the table
  validate SCENE [--set /pointer=value ...] [--print]
        check a scene without running it; --print writes the resolved scene
  plugins [TYPE|CATEGORY]
        list plugin types with their parameters, defaults, units and meaning
  schema
        print a JSON Schema of the scene language (for editors)
  docs
        print the scene-language reference (docs/scene-language.md)

options:
  --help       this text
  --version    the version of swell and of its plugin ABI

plugins are searched in the scene's "plugin_paths", then SWELL_PLUGIN_PATH
(colon-separated folders), then the installed plugin folder.

SIGINT (Ctrl-C) or SIGTERM during run or sweep: the step in progress is
finished, a rolling checkpoint written, the series closed and summary.json
marked "interrupted"; exit code 3. A second signal kills at once.

exit codes: 0 ok, 1 run failed, 2 bad input (scene, command line, plugin),
3 interrupted (resume with 'swell run --resume DIR' or the same 'swell sweep')
)";

struct Arguments {
    std::string command, scene, out, topic, from, resume;
    std::vector<swell::SetOverride> overrides;
    bool strict = false, quiet = false, print = false, json = false;
    long long steps = 50, warmup = 5;
};

// A whole number >= 0 given to `option`.
long long count(const std::string& text, const char* option) {
    std::size_t used = 0;
    long long n = -1;
    try {
        n = std::stoll(text, &used);
    } catch (const std::exception&) {
        used = 0;
    }
    if (used != text.size() || n < 0)
        throw swell::InputError(std::string(option) + " expects a whole number >= 0, found '" +
                                text + "'");
    return n;
}

Arguments parse(int argc, char** argv) {
    Arguments a;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty())
        throw swell::InputError("no command given; try 'swell --help'");
    a.command = args[0];
    for (std::size_t i = 1; i < args.size(); ++i) {
        const std::string& arg = args[i];
        auto value = [&](const char* option) {
            if (i + 1 >= args.size())
                throw swell::InputError(std::string(option) + " needs a value");
            return args[++i];
        };
        if (arg == "--set")
            a.overrides.push_back(swell::parse_set_override(value("--set")));
        else if (arg.rfind("--set=", 0) == 0)
            a.overrides.push_back(swell::parse_set_override(arg.substr(6)));
        else if (arg == "--out")
            a.out = value("--out");
        else if (arg == "--from")
            a.from = value("--from");
        else if (arg == "--resume" && a.command == "run")
            a.resume = value("--resume");
        else if (arg == "--strict")
            a.strict = true;
        else if (arg == "--quiet")
            a.quiet = true;
        else if (arg == "--print")
            a.print = true;
        else if (arg == "--json")
            a.json = true;
        else if (arg == "--steps")
            a.steps = count(value("--steps"), "--steps");
        else if (arg == "--warmup")
            a.warmup = count(value("--warmup"), "--warmup");
        else if (!arg.empty() && arg[0] == '-')
            throw swell::InputError("unknown option '" + arg + "'; try 'swell --help'");
        else if (a.command == "plugins" && a.topic.empty())
            a.topic = arg;
        else if ((a.command == "run" || a.command == "validate" || a.command == "bench" ||
                  a.command == "sweep") &&
                 a.scene.empty())
            a.scene = arg;
        else
            throw swell::InputError("unexpected argument '" + arg + "' for '" + a.command + "'");
    }
    if (!a.resume.empty()) {
        // The folder has the scene and the state; anything else would contradict them.
        if (!a.scene.empty())
            throw swell::InputError(
                "'swell run --resume DIR' takes the scene from DIR; found a "
                "scene file '" +
                a.scene + "' too");
        if (!a.overrides.empty() || !a.from.empty() || !a.out.empty())
            throw swell::InputError(
                "'swell run --resume DIR' takes the scene, the state and the "
                "folder from DIR; --set, --from and --out do not go with it");
        return a;
    }
    if (a.command == "sweep" && a.scene.empty())
        throw swell::InputError("'swell sweep' needs a sweep file");
    if (a.command == "sweep" && (!a.overrides.empty() || !a.from.empty()))
        throw swell::InputError(
            "'swell sweep' takes its overrides from the sweep file; --set and "
            "--from do not go with it");
    if ((a.command == "run" || a.command == "validate" || a.command == "bench") && a.scene.empty())
        throw swell::InputError("'swell " + a.command + "' needs a scene file");
    return a;
}

int list_plugins(const std::string& topic) {
    swell::PluginRegistry registry(swell::PluginRegistry::default_search_path());
    registry.load_all();
    bool any = false;
    for (const auto& [category, types] : registry.types()) {
        for (const auto& [name, info] : types) {
            if (!topic.empty() && topic != name && topic != category)
                continue;
            const auto* lib = registry.library_of(category, name);
            std::cout << swell::describe_type(info, lib ? lib->file.filename().string() : "?")
                      << "\n";
            any = true;
        }
    }
    if (!any && !topic.empty()) {
        std::vector<std::string> known = registry.known_types("");
        for (const auto& [category, types] : registry.types())
            known.push_back(category);
        std::string message =
            "no plugin type or category '" + topic + "'; known: " + swell::join_names(known);
        if (auto near = swell::closest_match(topic, known))
            message += "; did you mean '" + *near + "'?";
        throw swell::InputError(message);
    }
    if (!any)
        std::cout << "no plugins found\n";
    return swell::exit_code::ok;
}

int run(int argc, char** argv) {
    if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
        std::cout << usage;
        return swell::exit_code::ok;
    }
    if (argc >= 2 && std::strcmp(argv[1], "--version") == 0) {
        std::cout << "swell " << SWELL_SDK_VERSION_STRING << " (plugin ABI "
                  << SWELL_PLUGIN_ABI_VERSION << ")\n";
        return swell::exit_code::ok;
    }
    Arguments a = parse(argc, argv);
    if (a.command == "run" || a.command == "sweep")
        swell::install_interrupt_handlers();  // before anything takes long
    if (a.command == "run") {
        swell::RunOptions options;
        options.strict = a.strict;
        options.quiet = a.quiet;
        std::string scene_file = a.scene;
        if (!a.resume.empty()) {
            scene_file = swell::run_folder::resumable_scene(a.resume).string();
            options.out = a.resume;
            options.resume = true;
        } else {
            options.out = a.out;
            options.from = a.from;
        }
        swell::LoadedScene scene = swell::load_scene(scene_file, a.overrides);
        const swell::RunResult result = swell::run_scene(scene, options);
        return result.interrupted_by != 0 ? swell::exit_code::interrupted : swell::exit_code::ok;
    }
    if (a.command == "sweep") {
        swell::SweepOptions options;
        options.out = a.out;
        options.strict = a.strict;
        options.quiet = a.quiet;
        const swell::SweepResult result = swell::run_sweep(swell::load_sweep(a.scene), options);
        if (result.interrupted_by != 0)
            return swell::exit_code::interrupted;
        return result.failed > 0 ? swell::exit_code::run_failed : swell::exit_code::ok;
    }
    if (a.command == "bench") {
        swell::LoadedScene scene = swell::load_scene(a.scene, a.overrides);
        swell::BenchOptions options;
        options.steps = a.steps;
        options.warmup = a.warmup;
        options.from = a.from;
        const swell::BenchReport report = swell::bench_scene(scene, options);
        if (a.json)
            std::cout << swell::report_json(report).dump(2) << "\n";
        else
            std::cout << swell::format_report(report);
        return swell::exit_code::ok;
    }
    if (a.command == "validate") {
        // Everything a run checks before its first step: the scene, its plugins
        // and the objects they make, and the points the scene describes.
        swell::LoadedScene scene = swell::load_scene(a.scene, a.overrides);
        swell::Simulation simulation(scene);
        if (a.print) {
            std::cout << scene.resolved.dump(2) << "\n";
        } else {
            const auto& p = simulation.particles();
            std::cout << a.scene << ": valid; " << p.dimension() << "D, " << p.size() << " points ("
                      << p.count(swell::Kind::Fluid) << " fluid, " << p.count(swell::Kind::Wall)
                      << " wall, " << p.count(swell::Kind::Rigid) << " rigid, "
                      << p.count(swell::Kind::Ghost) << " ghost)\n";
        }
        return swell::exit_code::ok;
    }
    if (a.command == "plugins")
        return list_plugins(a.topic);
    if (a.command == "schema" || a.command == "docs") {
        swell::PluginRegistry registry(swell::PluginRegistry::default_search_path());
        registry.load_all();
        if (a.command == "schema")
            std::cout << swell::scene_json_schema(registry).dump(2) << "\n";
        else
            std::cout << swell::scene_reference_markdown(registry);
        return swell::exit_code::ok;
    }
    throw swell::InputError("unknown command '" + a.command +
                            "'; commands: run, sweep, bench, validate, plugins, schema, docs");
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(argc, argv);
    } catch (const swell::InputError& e) {
        std::fprintf(stderr, "swell: error: %s\n", e.what());
        return swell::exit_code::bad_input;
    } catch (const swell::RunError& e) {
        std::fprintf(stderr, "swell: run failed: %s\n", e.what());
        return swell::exit_code::run_failed;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "swell: internal error: %s\n", e.what());
        return swell::exit_code::run_failed;
    } catch (...) {
        // Plugin calls are guarded where they are made; this is the last net,
        // so that nothing ends the program through std::terminate.
        std::fprintf(stderr,
                     "swell: internal error: an exception not derived from std::exception\n");
        return swell::exit_code::run_failed;
    }
}
