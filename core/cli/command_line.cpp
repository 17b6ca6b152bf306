#include "cli/command_line.hpp"

#include <algorithm>
#include <cstring>
#include <functional>
#include <optional>

#include "errors.hpp"
#include "plugin/closest_match.hpp"

namespace swell::cli {

namespace {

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
        throw InputError(std::string(option) + " expects a whole number >= 0, found '" + text +
                         "'");
    return n;
}

// Threads and jobs: at least 1, and few enough to be meant (a typo of 40000
// would start that many processes).
int positive_count(const std::string& text, const char* option) {
    const long long n = count(text, option);
    if (n < 1 || n > 4096)
        throw InputError(std::string(option) + " expects a whole number from 1 to 4096, found '" +
                         text + "'");
    return static_cast<int>(n);
}

// One option, declared once: its name, its value's placeholder, its help, and
// what it sets in the parsed arguments. Parsing, `--help` and the generated
// reference (docs/commands.md) all read this table.
struct Option {
    const char* name;   // "--out"
    const char* value;  // "DIR"; nullptr for a flag
    const char* help;
    std::function<void(Arguments&, const std::string& value)> apply;  // value "" for a flag
};

// Every option once; each command lists those it takes.
const std::vector<Option>& options() {
    using A = Arguments;
    using V = const std::string&;
    static const std::vector<Option> all = {
        {"--set", "/pointer=value",
         "override a value of the scene (read as JSON, else as a string; repeatable), e.g. "
         "--set /time/end=2.5",
         [](A& a, V v) { a.overrides.push_back(parse_set_override(v)); }},
        {"--out", "DIR",
         "the folder to write into (default runs/<name>, the scene's or the sweep's)",
         [](A& a, V v) { a.out = v; }},
        {"--from", "CHECKPOINT",
         "start from a checkpoint's state with this scene's models and end time",
         [](A& a, V v) { a.from = v; }},
        {"--resume", "DIR",
         "continue the interrupted run in DIR from its newest rolling checkpoint",
         [](A& a, V v) { a.resume = v; }},
        {"--strict", nullptr, "refuse a time step over the stability limits (else a warning)",
         [](A& a, V) { a.strict = true; }},
        {"--quiet", nullptr,
         "print warnings and errors only: no progress and no info lines (log.txt keeps them)",
         [](A& a, V) { a.quiet = true; }},
        {"--print", nullptr, "print the resolved scene, every default filled in",
         [](A& a, V) { a.print = true; }},
        {"--json", nullptr, "print one JSON object instead of the table",
         [](A& a, V) { a.json = true; }},
        {"--skins", nullptr,
         "also report how often a neighbour list kept with a skin of 0.1, 0.2 or 0.5 h "
         "would have to be rebuilt over the measured steps (a measurement; swell lists every "
         "step)",
         [](A& a, V) { a.skins = true; }},
        {"--threads", "N",
         "OpenMP threads (default: OMP_NUM_THREADS, else every core; a sweep's members: the "
         "cores / --jobs); results do not depend on it",
         [](A& a, V v) { a.threads = positive_count(v, "--threads"); }},
        {"--jobs", "N",
         "members to run at once, each in a process of its own (default 1, in this process)",
         [](A& a, V v) { a.jobs = positive_count(v, "--jobs"); }},
        {"--member", "K",
         "run member K only (0-based, in the sweep file's order), e.g. a job "
         "array's task: --member $SLURM_ARRAY_TASK_ID",
         [](A& a, V v) { a.member = count(v, "--member"); }},
        {"--slurm", nullptr,
         "write DIR/slurm/: a Slurm job array of the members, a collecting job, submit.sh; run "
         "nothing",
         [](A& a, V) { a.slurm = true; }},
        {"--collect", nullptr,
         "run nothing: write DIR/sweep.json with each member's state, list those that did not "
         "finish (exit code 1 if any)",
         [](A& a, V) { a.collect = true; }},
        {"--steps", "N", "steps to time (default 50)",
         [](A& a, V v) { a.steps = count(v, "--steps"); }},
        {"--warmup", "N", "unmeasured steps before them (default 5)",
         [](A& a, V v) { a.warmup = count(v, "--warmup"); }},
        {"--help", nullptr, "this text", [](A& a, V) { a.help = true; }},
    };
    return all;
}

struct Command {
    const char* name;
    const char* file;                // the positional argument, "SCENE"; nullptr: none
    bool file_optional;              // plugins' TYPE|CATEGORY may be left out
    const char* synopsis;            // after "swell NAME", one line per form
    const char* summary;             // for the overview
    const char* details;             // for the command's own help, after the summary
    std::vector<std::string> takes;  // option names
};

const std::vector<Command>& commands() {
    static const std::vector<Command> all = {
        {"run",
         "SCENE",
         false,
         "SCENE [--set /pointer=value ...] [--out DIR] [--from CHECKPOINT] [--threads N] "
         "[--strict]\n"
         "      [--quiet]\n"
         "--resume DIR [--threads N] [--strict] [--quiet]",
         "run a scene; the run folder (default runs/<name>) gets the resolved\n"
         "scene, log.txt, series.csv, summary.json, ParaView frames and\n"
         "final.checkpoint",
         "--from continues from a checkpoint's state with this scene's models and\n"
         "end time (e.g. a sweep from one relaxed state). --resume DIR continues\n"
         "the interrupted run in DIR from its newest rolling checkpoint with the\n"
         "scene it saved (DIR/scene.resolved.json); its series files are cut back\n"
         "to the checkpoint and appended to, so they end up as an uninterrupted\n"
         "run's. A scene refused (exit code 2) writes nothing.\n"
         "\n"
         "SIGINT (Ctrl-C) or SIGTERM: the step in progress is finished, a rolling\n"
         "checkpoint written, the series closed and summary.json marked\n"
         "\"interrupted\"; exit code 3. A second signal kills at once.",
         {"--set", "--out", "--from", "--resume", "--threads", "--strict", "--quiet", "--help"}},
        {"sweep",
         "SWEEP",
         false,
         "SWEEP [--out DIR] [--jobs N] [--threads N] [--strict] [--quiet]\n"
         "SWEEP --member K [--out DIR] [--threads N] [--strict] [--quiet]\n"
         "SWEEP --slurm [--out DIR] [--threads N] [--strict]\n"
         "SWEEP --collect [--out DIR]",
         "run each member of a sweep file (a base scene and sets of --set\n"
         "overrides, or a grid of values) in DIR/<member> (default\n"
         "runs/<sweep name>); run again, it skips finished members and resumes\n"
         "an interrupted one",
         "Every member's scene is checked before the first runs. --jobs N runs N\n"
         "members at once (each with cores/N threads unless --threads says), with\n"
         "one progress line; their consoles go to DIR/logs/. A member's folder is\n"
         "the same whichever way it ran (timings aside). On a cluster, --slurm\n"
         "writes a job array whose tasks run --member $SLURM_ARRAY_TASK_ID, and a\n"
         "job that runs --collect after it (see docs/controllers-and-sweeps.md).\n"
         "Exit code 1 if a member failed (or, with --collect, did not finish), 3\n"
         "if interrupted (run the same command again).",
         {"--out", "--jobs", "--threads", "--member", "--slurm", "--collect", "--strict", "--quiet",
          "--help"}},
        {"bench",
         "SCENE",
         false,
         "SCENE [--steps N] [--warmup N] [--from CHECKPOINT] [--set ...] [--threads N] [--json]\n"
         "      [--skins]",
         "time N steps (default 50, after 5 unmeasured) without output: points,\n"
         "particle-steps and neighbour interactions per second, the share of\n"
         "each phase",
         "",
         {"--steps", "--warmup", "--from", "--set", "--threads", "--json", "--skins", "--help"}},
        {"validate",
         "SCENE",
         false,
         "SCENE [--set /pointer=value ...] [--print] [--strict]",
         "check a scene without running it: everything a run checks before its\n"
         "first step; --print writes the resolved scene",
         "Warnings (things that may be meant, such as a wall reaching past a\n"
         "face, or a time step over the stability limits) go to stderr; the\n"
         "scene is valid when the exit code is 0. --strict refuses a time step\n"
         "over the limits, as 'swell run --strict' does.",
         {"--set", "--print", "--strict", "--help"}},
        {"plugins",
         "TYPE|CATEGORY",
         true,
         "[TYPE|CATEGORY]",
         "list plugin types with their parameters, defaults, units and meaning",
         "",
         {"--help"}},
        {"schema",
         nullptr,
         false,
         "",
         "print a JSON Schema of the scene language (for editors)",
         "",
         {"--help"}},
        {"docs",
         "TOPIC",
         true,
         "[scene-language|commands]",
         "print a reference in Markdown: the scene language (the default;\n"
         "docs/scene-language.md) or this command line (docs/commands.md)",
         "Both are generated from the declarations the program itself reads (the\n"
         "plugins' parameters, the command line's table), so they cannot fall\n"
         "behind it; the tests check that the committed files are current.",
         {"--help"}},
        {"help",
         "COMMAND",
         true,
         "[COMMAND]",
         "this overview, or a command's options",
         "",
         {"--help"}},
    };
    return all;
}

const Command* find_command(const std::string& name) {
    for (const auto& c : commands())
        if (name == c.name)
            return &c;
    return nullptr;
}

const Option& find_option(const std::string& name) {
    for (const auto& o : options())
        if (name == o.name)
            return o;
    throw std::logic_error("no option " + name);
}

std::vector<std::string> command_names() {
    std::vector<std::string> names;
    for (const auto& c : commands())
        names.push_back(c.name);
    return names;
}

[[noreturn]] void unknown_command(const std::string& name) {
    std::string message =
        "unknown command '" + name + "'; commands: " + join_names(command_names());
    if (auto near = closest_match(name, command_names()))
        message += "; did you mean '" + *near + "'?";
    throw InputError(message);
}

// The synopsis lines of a command, each "swell NAME ...".
std::string synopsis(const Command& c, const char* first_prefix, const char* next_prefix) {
    std::string text;
    std::string lines = c.synopsis;
    std::size_t start = 0;
    bool first = true;
    while (true) {
        const std::size_t end = lines.find('\n', start);
        const std::string line = lines.substr(start, end - start);
        text.append(first ? first_prefix : next_prefix);
        if (!line.empty() && line[0] == ' ')  // the previous form, continued
            text.append(std::string(6 + std::strlen(c.name), ' ')).append(line.substr(1));
        else
            text.append("swell ").append(c.name).append(line.empty() ? "" : " " + line);
        text.append("\n");
        first = false;
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    return text;
}

std::string indented(const std::string& text, const std::string& indent) {
    std::string out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t end = text.find('\n', start);
        const std::string line = text.substr(start, end - start);
        if (!line.empty())
            out.append(indent).append(line);
        out.append("\n");
        if (end == std::string::npos)
            break;
        start = end + 1;
    }
    return out;
}

// `left`, padded to `column`, then `words` folded to lines of at most
// `width` characters, the later ones indented to `column`.
std::string wrapped(std::string left, const std::string& words, std::size_t column,
                    std::size_t width) {
    if (left.size() + 2 > column)
        left += "\n" + std::string(column, ' ');
    else
        left.resize(column, ' ');
    std::string text = left;
    std::size_t line_length = column, start = 0;
    bool first_word = true;
    while (start < words.size()) {
        std::size_t end = words.find(' ', start);
        if (end == std::string::npos)
            end = words.size();
        const std::string word = words.substr(start, end - start);
        if (!first_word && line_length + 1 + word.size() > width) {
            text += "\n" + std::string(column, ' ');
            line_length = column;
        } else if (!first_word) {
            text += ' ';
            ++line_length;
        }
        text += word;
        line_length += word.size();
        first_word = false;
        start = end + 1;
    }
    return text + "\n";
}

}  // namespace

namespace {

// What holds for every command: the overview's closing paragraphs and the
// reference's, one text (lines of at most 80 characters).
const char* const plugin_search_text =
    "plugins are searched in the scene's \"plugin_paths\", then SWELL_PLUGIN_PATH\n"
    "(colon-separated folders), then the installed plugin folder.";
const char* const signals_text =
    "SIGINT (Ctrl-C) or SIGTERM during run or sweep: the step in progress is\n"
    "finished, a rolling checkpoint written, the series closed and summary.json\n"
    "marked \"interrupted\"; exit code 3. A second signal kills at once.";
const char* const exit_codes_text =
    "exit codes: 0 ok, 1 run failed, 2 bad input (scene, command line, plugin),\n"
    "3 interrupted (resume with 'swell run --resume DIR' or the same 'swell sweep')";

// Text folded for the terminal, unfolded for Markdown: single line breaks
// become spaces, blank lines stay paragraph breaks.
std::string unfolded(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] != '\n') {
            out += text[i];
        } else if (i + 1 < text.size() && text[i + 1] == '\n') {
            out += "\n\n";
            ++i;
        } else {
            out += ' ';
        }
    }
    return out;
}

// Text for Markdown: '<' and '>' shown as themselves (runs/<name> is not
// an HTML tag), and in a table cell no '|' ending the cell early.
std::string markdown(const std::string& text, bool in_cell = false) {
    std::string out;
    for (char c : text) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '|' && in_cell)
            out += "\\|";
        else
            out += c;
    }
    return out;
}
std::string cell(const std::string& text) {
    return markdown(text, true);
}
// A sentence from a fragment of help: "run a scene" -> "Run a scene".
std::string sentence(std::string text) {
    if (!text.empty() && text[0] >= 'a' && text[0] <= 'z')
        text[0] = static_cast<char>(text[0] - 'a' + 'A');
    return text;
}

}  // namespace

std::string overview() {
    std::string text = "usage: swell COMMAND [ARGS]\n\ncommands:\n";
    for (const auto& c : commands()) {
        text += synopsis(c, "  ", "  ");
        text += indented(c.summary, "        ");
    }
    text +=
        "\n"
        "options:\n"
        "  --help       this text; 'swell COMMAND --help' (or 'swell help COMMAND'):\n"
        "               that command's options\n"
        "  --version    the version of swell and of its plugin ABI\n"
        "\n";
    text +=
        std::string(plugin_search_text) + "\n\n" + signals_text + "\n\n" + exit_codes_text + "\n";
    return text;
}

std::string command_help(const std::string& name) {
    const Command* c = find_command(name);
    if (!c)
        unknown_command(name);
    std::string text = synopsis(*c, "usage: ", "       ");
    text += "\n" + std::string(c->summary) + "\n";
    if (*c->details)
        text += "\n" + std::string(c->details) + "\n";
    text += "\noptions:\n";
    for (const auto& name_taken : c->takes) {
        const Option& o = find_option(name_taken);
        std::string left = std::string("  ") + o.name;
        if (o.value)
            left += std::string(" ") + o.value;
        text += wrapped(left, o.help, 26, 80);
    }
    return text;
}

std::string commands_reference_markdown() {
    std::string md =
        "# The swell command line\n"
        "\n"
        "Generated by `swell docs commands` from the table the command line is parsed\n"
        "from (core/cli/command_line.cpp): do not edit; regenerate with\n"
        "`cmake --build build --target commands_doc`. Each command's own help is\n"
        "`swell COMMAND --help`.\n"
        "\n"
        "Options take `--name VALUE` or `--name=VALUE`; an option the command does\n"
        "not take is refused by name. `swell --help` lists the commands,\n"
        "`swell --version` prints the version of swell and of its plugin ABI.\n"
        "\n";
    md += "| command | what it does |\n|---|---|\n";
    for (const auto& c : commands())
        md += "| [`" + std::string(c.name) + "`](#swell-" + c.name + ") | " +
              cell(unfolded(c.summary)) + " |\n";
    md += "\n" + sentence(unfolded(plugin_search_text)) + "\n\n" + unfolded(signals_text) + "\n\n" +
          "Exit codes: `0` ok, `1` the run failed, `2` bad input (scene, command line,\n"
          "plugin), `3` interrupted (resume with `swell run --resume DIR` or the same\n"
          "`swell sweep`).\n";
    for (const auto& c : commands()) {
        md += "\n## swell " + std::string(c.name) + "\n\n```\n" + synopsis(c, "", "") + "```\n\n";
        md += sentence(markdown(unfolded(c.summary))) + ".\n";
        if (*c.details)
            md += "\n" + markdown(unfolded(c.details)) + "\n";
        md += "\n| option | meaning |\n|---|---|\n";
        for (const auto& name_taken : c.takes) {
            const Option& o = find_option(name_taken);
            std::string left =
                std::string("`") + o.name + (o.value ? std::string(" ") + o.value : "") + "`";
            md += "| " + cell(left) + " | " + cell(o.help) + " |\n";
        }
    }
    return md;
}

namespace {

// The steps of parsing, in order.

// `swell --help`, `swell --version`, or the command's name, which must exist.
const Command* read_command(const std::vector<std::string>& args, Arguments& a) {
    if (args.empty())
        throw InputError("no command given; try 'swell --help'");
    if (args[0] == "--help" || args[0] == "-h") {
        a.help = true;
        return nullptr;
    }
    if (args[0] == "--version") {
        a.version = true;
        return nullptr;
    }
    if (!args[0].empty() && args[0][0] == '-')
        throw InputError("unknown option '" + args[0] + "' before the command; try 'swell --help'");
    a.command = args[0];
    const Command* command = find_command(a.command);
    if (!command)
        unknown_command(a.command);
    return command;
}

// Help wins over everything else on the line, as in git.
bool asks_for_help(const std::vector<std::string>& args) {
    return std::any_of(args.begin() + 1, args.end(),
                       [](const std::string& arg) { return arg == "--help" || arg == "-h"; });
}

// The one argument that is not an option: the scene, the sweep file, the topic.
void read_positional(const Command& command, const std::string& arg, Arguments& a) {
    if (!arg.empty() && arg[0] == '-')
        throw InputError("unknown option '" + arg + "' for 'swell " + a.command + "'; see 'swell " +
                         a.command + " --help'");
    std::string& file = a.command == "plugins" || a.command == "docs" ? a.topic : a.scene;
    if (!command.file || !file.empty())
        throw InputError("unexpected argument '" + arg + "' for '" + a.command + "'; see 'swell " +
                         a.command + " --help'");
    file = arg;
}

// The option `name` as this command takes it, or an error that says what it takes.
const Option& option_taken(const Command& command, const std::string& name) {
    if (std::string(command.name) == "sweep" && (name == "--set" || name == "--from"))
        throw InputError(
            "'swell sweep' takes its overrides from the sweep file; --set and --from do not "
            "go with it (the sweep's \"set\" and \"from\" do)");
    const auto& all = options();
    const auto known =
        std::find_if(all.begin(), all.end(), [&](const Option& o) { return name == o.name; });
    const bool taken =
        std::find(command.takes.begin(), command.takes.end(), name) != command.takes.end();
    if (known != all.end() && taken)
        return *known;
    std::string message =
        known == all.end()
            ? "unknown option '" + name + "' for 'swell " + command.name + "'"
            : "'swell " + std::string(command.name) + "' takes no option '" + name + "'";
    message += "; its options: " + join_names(command.takes);
    if (auto near = closest_match(name, command.takes))
        message += "; did you mean '" + *near + "'?";
    throw InputError(message);
}

// `--name VALUE` or `--name=VALUE` at args[i]; moves i past a separate value.
void read_option(const Command& command, const std::vector<std::string>& args, std::size_t& i,
                 Arguments& a) {
    const std::string& arg = args[i];
    const std::size_t eq = arg.find('=');
    const std::string name = arg.substr(0, eq);
    const Option& option = option_taken(command, name);
    std::string value;
    if (option.value) {
        if (eq != std::string::npos) {
            value = arg.substr(eq + 1);
        } else {
            if (i + 1 >= args.size())
                throw InputError(name + " needs a value (" + option.value + ")");
            value = args[++i];
        }
    } else if (eq != std::string::npos) {
        throw InputError(name + " takes no value, found '" + arg + "'");
    }
    option.apply(a, value);
}

// What no single option can say: the sweep's modes exclude each other.
void check_sweep_modes(const Arguments& a) {
    const int modes = (a.member >= 0) + a.slurm + a.collect + (a.jobs > 1);
    if (modes > 1)
        throw InputError(
            "'swell sweep' takes one of --jobs N, --member K, --slurm and --collect, found " +
            std::to_string(modes));
    if (a.collect && (a.threads > 0 || a.strict || a.quiet))
        throw InputError(
            "'swell sweep --collect' runs nothing; --threads, --strict and "
            "--quiet do not go with it");
}

// The folder has the scene and the state; anything else would contradict them.
void check_resume(const Arguments& a) {
    if (!a.scene.empty())
        throw InputError(
            "'swell run --resume DIR' takes the scene from DIR; found a "
            "scene file '" +
            a.scene + "' too");
    if (!a.overrides.empty() || !a.from.empty() || !a.out.empty())
        throw InputError(
            "'swell run --resume DIR' takes the scene, the state and the "
            "folder from DIR; --set, --from and --out do not go with it");
}

}  // namespace

Arguments parse_command_line(int argc, char** argv) {
    Arguments a;
    const std::vector<std::string> args(argv + 1, argv + argc);
    const Command* command = read_command(args, a);
    if (!command)
        return a;  // --help or --version
    if (asks_for_help(args)) {
        a.help = true;
        a.help_for = a.command;
        return a;
    }
    for (std::size_t i = 1; i < args.size(); ++i) {
        if (args[i].size() < 2 || args[i].compare(0, 2, "--") != 0)
            read_positional(*command, args[i], a);
        else
            read_option(*command, args, i, a);
    }
    if (a.command == "sweep")
        check_sweep_modes(a);
    if (a.command == "help") {
        a.help = true;
        a.help_for = a.scene;
        if (!a.help_for.empty() && !find_command(a.help_for))
            unknown_command(a.help_for);
        return a;
    }
    if (a.command == "docs" && !a.topic.empty() && a.topic != "scene-language" &&
        a.topic != "commands")
        throw InputError("'swell docs' prints 'scene-language' or 'commands', found '" + a.topic +
                         "'");
    if (!a.resume.empty()) {
        check_resume(a);
        return a;
    }
    if (command->file && !command->file_optional && a.scene.empty())
        throw InputError("'swell " + a.command + "' needs " +
                         (a.command == "sweep" ? std::string("a sweep file") : "a scene file") +
                         "; see 'swell " + a.command + " --help'");
    return a;
}

}  // namespace swell::cli
