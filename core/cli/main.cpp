// The `swell` command line. Exit codes: 0 ok, 1 the run failed, 2 bad input
// (scene, command line or a plugin the scene needs), 3 interrupted by SIGINT
// or SIGTERM with a checkpoint written. See `swell --help`; the arguments
// are parsed and described in command_line.cpp.
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command_line.hpp"
#include "errors.hpp"
#include "parallel/ranks.hpp"
#include "plugin/closest_match.hpp"
#include "plugin/plugin_registry.hpp"
#include "run/bench.hpp"
#include "run/interruption.hpp"
#include "run/probes.hpp"
#include "run/run_folder.hpp"
#include "run/runner.hpp"
#include "run/threads.hpp"
#include "scene/scene_loader.hpp"
#include "scene/scene_reference.hpp"
#include "simulation/simulation.hpp"
#include "sweep/member_processes.hpp"
#include "sweep/slurm_script.hpp"
#include "sweep/sweep_runner.hpp"
#include "swell/version.hpp"

namespace {

// Warnings of the scene loader where no run log prints them (validate, bench).
void print_warnings(const swell::LoadedScene& scene) {
    for (const auto& warning : scene.warnings)
        std::fprintf(stderr, "swell: warning: %s\n", warning.c_str());
    for (const auto& note : scene.notes)
        std::fprintf(stderr, "swell: note: %s\n", note.c_str());
}

int sweep(const swell::cli::Arguments& a) {
    const swell::SweepSpec spec = swell::load_sweep(a.scene);
    swell::SweepOptions options;
    options.out = a.out;
    options.strict = a.strict;
    options.quiet = a.quiet;
    options.jobs = a.jobs;
    options.threads = a.threads;
    if (a.slurm) {
        const auto scripts = swell::write_slurm_scripts(spec, options, swell::this_executable());
        std::cout << "wrote " << scripts.members.string() << " (" << spec.members.size()
                  << " array tasks), " << scripts.collect.string() << " and "
                  << scripts.submit.string() << "\nsubmit with: bash " << scripts.submit.string()
                  << "\n";
        return swell::exit_code::ok;
    }
    if (a.collect) {
        const auto states = swell::collect_sweep(spec, options);
        std::size_t finished = 0;
        for (const auto& s : states) {
            if (s.status == "finished") {
                ++finished;
                continue;
            }
            std::cout << s.name << ": " << s.status << (s.error.empty() ? "" : ": " + s.error)
                      << "\n";
        }
        std::cout << finished << " of " << states.size() << " members finished; states in "
                  << (swell::sweep_folder(spec, options) / "sweep.json").string() << "\n";
        return finished == states.size() ? swell::exit_code::ok : swell::exit_code::run_failed;
    }
    const swell::SweepResult result =
        a.member >= 0 ? swell::run_sweep_member(spec, static_cast<std::size_t>(a.member), options)
                      : swell::run_sweep(spec, options);
    if (result.interrupted_by != 0)
        return swell::exit_code::interrupted;
    return result.failed > 0 ? swell::exit_code::run_failed : swell::exit_code::ok;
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
    const swell::cli::Arguments a = swell::cli::parse_command_line(argc, argv);
    if (a.help) {
        std::cout << (a.help_for.empty() ? swell::cli::overview()
                                         : swell::cli::command_help(a.help_for));
        return swell::exit_code::ok;
    }
    if (a.version) {
        std::cout << "swell " << SWELL_SDK_VERSION_STRING << " (plugin ABI "
                  << SWELL_PLUGIN_ABI_VERSION << ")\n";
        return swell::exit_code::ok;
    }
    if (a.command == "run" || a.command == "sweep")
        swell::install_interrupt_handlers();  // before anything takes long
    if (a.threads > 0) {
        swell::use_threads(a.threads);
        // Open MPI binds a rank to one core unless told otherwise (as do
        // taskset and some Slurm set-ups): the threads would then share it
        // and run no faster than one.
        const int cores = swell::machine_cores();
        if (a.threads > cores)
            std::fprintf(stderr,
                         "swell: warning: --threads %d, but this process may run on only %d "
                         "CPU(s) (its CPU affinity: mpirun binds each rank to one core unless "
                         "started with --bind-to none or --map-by slot:PE=%d); its threads will "
                         "share them\n",
                         a.threads, cores, a.threads);
    }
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
    if (a.command == "sweep")
        return sweep(a);
    if (a.command == "bench") {
        swell::LoadedScene scene = swell::load_scene(a.scene, a.overrides);
        print_warnings(scene);
        swell::BenchOptions options;
        options.steps = a.steps;
        options.warmup = a.warmup;
        options.from = a.from;
        options.skins = a.skins;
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
        print_warnings(scene);
        swell::Simulation simulation(scene);
        const swell::TimeStepCheck step =
            swell::check_time_step(simulation, a.strict, scene.source);
        swell::Probes::check(scene.resolved["probes"], simulation, scene.source);
        if (step.warning)
            std::fprintf(stderr, "swell: warning: %s\n", step.warning->c_str());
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
    if (a.command == "docs" && a.topic == "commands") {
        std::cout << swell::cli::commands_reference_markdown();
        return swell::exit_code::ok;
    }
    if (a.command == "schema" || a.command == "docs") {
        swell::PluginRegistry registry(swell::PluginRegistry::default_search_path());
        registry.load_all();
        if (a.command == "schema")
            std::cout << swell::scene_json_schema(registry).dump(2) << "\n";
        else
            std::cout << swell::scene_reference_markdown(registry);
        return swell::exit_code::ok;
    }
    throw std::logic_error("command '" + a.command + "' parsed but not run");
}

}  // namespace

// OpenMP's threads wait for the next parallel region by spinning (GCC's
// libgomp spins for up to 300,000 iterations before it sleeps). On a machine
// whose other cores are busy, a spinning thread takes a core from the one
// that has work, and two threads ran 1.7 times slower than one (the surfing
// scene's bench, one other process spinning; docs/performance.md, "Threads on
// a shared machine"). With OMP_WAIT_POLICY=passive they sleep at once: never
// slower than one thread there, and within 1-2% of spinning on an idle
// machine. The runtime reads the variable when it is loaded, before main, so
// swell starts itself again with it set, unless the user set it (active
// restores spinning).
void wait_passively_unless_told(char** argv) {
    if (std::getenv("OMP_WAIT_POLICY") != nullptr)
        return;
    if (setenv("OMP_WAIT_POLICY", "passive", 1) != 0)
        return;
    execv("/proc/self/exe", argv);
    // Not started again (no /proc): the run goes on with the runtime's default.
}

int main(int argc, char** argv) {
    wait_passively_unless_told(argv);
    const swell::MpiSession mpi(argc, argv);
    if (mpi.ranks().size() > 1) {
        // Until a simulation can be split over ranks, N copies of the same run
        // would write one folder at once: refused on every rank (no rank waits
        // for another), said once.
        if (mpi.ranks().root())
            std::fprintf(stderr,
                         "swell: error: started as %d MPI ranks, but this version runs a "
                         "simulation on one rank; start it without mpirun or srun, or with one "
                         "task (mpirun -np 1), and use --threads for this machine's cores "
                         "(docs/parallel.md)\n",
                         mpi.ranks().size());
        return swell::exit_code::bad_input;
    }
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
