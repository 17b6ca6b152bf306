// The `swell` command line: what each command takes, parsed and described
// from one table (command_line.cpp), where each option is declared once with
// what it sets, so that `swell --help`, `swell COMMAND --help` (or `swell help
// COMMAND`), the generated reference docs/commands.md and the parser cannot
// disagree, and an option another command takes is refused by name instead of
// ignored.
#pragma once

#include <string>
#include <vector>

#include "scene/scene_loader.hpp"

namespace swell::cli {

struct Arguments {
    std::string command;
    std::string help_for;  // set (to the command, or "" for the overview) when help was asked
    bool help = false;
    bool version = false;
    std::string scene;  // the command's file: a scene, a sweep
    std::string topic;  // plugins TYPE|CATEGORY; docs scene-language|commands
    std::string out, from, resume;
    std::vector<SetOverride> overrides;
    bool strict = false, quiet = false, print = false, json = false;
    bool skins = false;  // bench: how often a neighbour list with a skin would be rebuilt
    long long steps = 50, warmup = 5;
    int threads = 0;        // --threads; 0 = the default
    int jobs = 1;           // sweep --jobs
    long long member = -1;  // sweep --member; -1 = every member
    bool slurm = false, collect = false;
};

// Throws InputError (exit code 2) naming the argument, what was expected and
// what the command takes.
Arguments parse_command_line(int argc, char** argv);

// `swell --help`: every command, one paragraph each.
std::string overview();
// `swell COMMAND --help`: its synopsis, what it does and each option. Throws
// InputError for a command that does not exist.
std::string command_help(const std::string& command);
// `swell docs commands`: every command and option in Markdown (docs/commands.md).
std::string commands_reference_markdown();

}  // namespace swell::cli
