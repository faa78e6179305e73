// eomgen - derives equations of motion from models.def and emits C.
//
// Stages run in one direction: parse -> model -> derivation -> emission (in memory) -> files.
// Nothing is written until every selected model has been generated, so a failure leaves every
// existing output file untouched.
#include <ginac/ginac.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <cerrno>
#include <functional>
#include <pthread.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <iostream>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "lang/budget.h"
#include "emit/emit.h"
#include "rk/erk_kernels.h"
#include "output/output_files.h"
#include "lang/parser.h"
#include "app/data_dir.h"
#include "app/pipeline.h"
#include "rk/stability.h"
#include "linearize/linearize_command.h"
#include "tex/latex_command.h"

using namespace eomgen;

namespace {

const char *const kUsage =
    "usage: eomgen [options] MODELS.def\n"
    "       eomgen stability [--method NAME | --all] [--tableaus FILE]   (see eomgen stability --help)\n"
    "       eomgen erk-kernels [--tableaus FILE] [-o DIR]   (see eomgen erk-kernels --help)\n"
    "       eomgen linearize [--model NAME] [--at STATE=VALUE ...] [--equilibrium] ... MODELS.def\n"
    "                        (see eomgen linearize --help)\n"
    "       eomgen latex [--model NAME] [-o FILE] MODELS.def   (the equations as LaTeX; see eomgen latex --help)\n"
    "A subcommand (stability, erk-kernels, linearize, latex) comes first; the options below are\n"
    "the generator's, not the subcommands'.\n"
    "\n"
    "Derives the equations of motion of every model in MODELS.def and emits C into the output\n"
    "directory: <model>.h and <model>.c per model, and eom_models.c (the registry).\n"
    "\n"
    "options:\n"
    "  -o DIR            output directory (default: generated)\n"
    "  --model NAME      generate only this model (repeatable); the registry still lists all\n"
    "  --check           parse and derive every model, write nothing\n"
    "  --templates DIR   directory of the templates (default: the installed ones, found from\n"
    "                    eomgen's own location; for eomgen in a build tree, the source tree's)\n"
    "  --real TYPE       the real type of the emitted C, double or float, for every model (default:\n"
    "                    each model's `real` line, double without one)\n"
    "  --cache-dir DIR   skip models whose text, templates and generator are unchanged since the\n"
    "                    last run that used this cache\n"
    "  --stats           print the operation count and stack estimate of each emitted function\n"
    "  --spelling S      how rhs, jac_x and jac_u of a mechanical model solve for udot: auto (the\n"
    "                    default) takes the articulated-body recursion where the model admits it and\n"
    "                    it counts fewer operations than M, f and the LDL^T solve; articulated takes\n"
    "                    it wherever the model admits it; mass_matrix never (docs/generator.md)\n"
    "  --jac-x-form F    how jac_x by the articulated recursion's closed-form derivatives prints its\n"
    "                    state columns: auto (the default: loops from 8 speeds on), straight_line\n"
    "                    (per column), or loops (over the columns, per link; docs/generator.md)\n"
    "  --piece-operations N  print a function longer than N operations (default 2000) as piece\n"
    "                    functions of at most N each that hand values on through a workspace\n"
    "  --timings         print the wall time of each generation stage (to stderr)\n"
    "  --symbol-offset N make N symbols first (the output must not change: a determinism test)\n"
    "  -h, --help        this text\n"
    "\n"
    "Exit status: 0 on success; 1 on an error in the model file (reported as file:line:col: message);\n"
    "2 on bad usage or an I/O error.\n";

struct Options {
    std::string out_dir = "generated";
    std::string templates;  // empty: default_templates_dir()
    std::string cache_dir;
    std::string input;
    std::optional<RealType> real;
    std::vector<std::string> only;
    bool check = false;
    bool stats = false;
    bool timings = false;
    long symbol_offset = 0;
    SpellingChoice spelling = SpellingChoice::automatic;
    JacXForm jac_x_form = JacXForm::automatic;
    long piece_operations = kDefaultPieceOperations;
};

// Wall time of each generation stage, printed to stderr with --timings.
class Stopwatch {
public:
    Stopwatch(bool on, std::string model) : on_(on), model_(std::move(model)), last_(std::chrono::steady_clock::now()) {}
    void lap(const char *stage)
    {
        if (!on_) return;
        auto now = std::chrono::steady_clock::now();
        std::cerr << model_ << " " << stage << " " << std::chrono::duration<double>(now - last_).count() << " s\n";
        // the next stage starts after the printing: the first print of a double runs code the
        // stages do not
        last_ = std::chrono::steady_clock::now();
    }

private:
    bool on_;
    std::string model_;
    std::chrono::steady_clock::time_point last_;
};

[[noreturn]] void usage_error(const std::string &msg)
{
    std::cerr << "eomgen: " << msg << "\n(see eomgen --help)\n";
    std::exit(2);
}

// The subcommands main() dispatches on argv[1]; one given later is a usage error, not a file name.
bool is_subcommand(const std::string &a)
{
    for (const char *s : {"stability", "erk-kernels", "linearize", "latex"})
        if (a == s) return true;
    return false;
}

Options parse_args(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        std::string a = argv[i];
        auto value = [&](const char *flag) -> std::string {
            if (i + 1 >= argc) usage_error(std::string("option ") + flag + " needs a value");
            return argv[++i];
        };
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (a == "-o") {
            o.out_dir = value("-o");
        } else if (a == "--model") {
            o.only.push_back(value("--model"));
        } else if (a == "--templates") {
            o.templates = value("--templates");
        } else if (a == "--real") {
            const std::string r = value("--real");
            const auto type = real_type_named(r);
            if (!type) usage_error("--real takes double or float, not '" + r + "'");
            o.real = *type;
        } else if (a == "--cache-dir") {
            o.cache_dir = value("--cache-dir");
        } else if (a == "--check") {
            o.check = true;
        } else if (a == "--spelling") {
            const std::string v = value("--spelling");
            if (v == "auto")
                o.spelling = SpellingChoice::automatic;
            else if (v == "articulated")
                o.spelling = SpellingChoice::articulated;
            else if (v == "mass_matrix")
                o.spelling = SpellingChoice::mass_matrix;
            else
                usage_error("--spelling takes auto, articulated or mass_matrix, not '" + v + "'");
        } else if (a == "--jac-x-form") {
            const std::string v = value("--jac-x-form");
            if (v == "auto")
                o.jac_x_form = JacXForm::automatic;
            else if (v == "straight_line")
                o.jac_x_form = JacXForm::straight_line;
            else if (v == "loops")
                o.jac_x_form = JacXForm::loops;
            else
                usage_error("--jac-x-form takes auto, straight_line or loops, not '" + v + "'");
        } else if (a == "--piece-operations") {
            const std::string n = value("--piece-operations");
            const bool digits = !n.empty() && n.size() <= 9 && n.find_first_not_of("0123456789") == std::string::npos;
            o.piece_operations = digits ? std::strtol(n.c_str(), nullptr, 10) : 0;
            if (o.piece_operations < 1) usage_error("--piece-operations takes a whole number from 1 to 999999999, not '" + n + "'");
        } else if (a == "--stats") {
            o.stats = true;
        } else if (a == "--timings") {
            o.timings = true;
        } else if (a == "--symbol-offset") {
            // digits only: strtol alone would take leading blanks, a sign and overflowing values
            const std::string n = value("--symbol-offset");
            const bool digits = !n.empty() && n.size() <= 6 && n.find_first_not_of("0123456789") == std::string::npos;
            o.symbol_offset = digits ? std::strtol(n.c_str(), nullptr, 10) : -1;
            if (o.symbol_offset < 0 || o.symbol_offset > 100000)
                usage_error("--symbol-offset takes a whole number from 0 to 100000, not '" + n + "'");
        } else if (!a.empty() && a[0] == '-') {
            usage_error("unknown option '" + a + "'");
        } else if (struct stat st; is_subcommand(a) && stat(a.c_str(), &st) != 0) {  // not a file of that name
            usage_error("the subcommand '" + a + "' must come first, before any option: eomgen " + a +
                        " [options] (see eomgen " + a + " --help)");
        } else if (o.input.empty()) {
            o.input = a;
        } else {
            usage_error("more than one model file given");
        }
    }
    if (o.input.empty()) usage_error("no model file given");
    return o;
}

// The generator's own bytes: a rebuilt eomgen must not reuse output cached by an older one.
std::string generator_digest()
{
    std::string self;
    if (!read_whole_file("/proc/self/exe", &self)) return "unknown";
    return hex64(fnv1a64(self));
}

int generate(const Options &opt)
{
    // GiNaC numbers its symbols in the order they are made and orders terms by hashes of those
    // numbers, so making some first changes every model's term order; the emitted code must not
    // depend on it (tests/gen/determinism.sh)
    std::vector<GiNaC::symbol> offset(static_cast<size_t>(opt.symbol_offset));
    std::string source;
    struct stat input_stat;
    if (stat(opt.input.c_str(), &input_stat) == 0 && S_ISDIR(input_stat.st_mode)) {
        std::cerr << opt.input << ": is a directory, not a model file\n";
        return 2;
    }
    if (!read_whole_file(opt.input, &source)) {
        std::cerr << opt.input << ": cannot read the model file\n";
        return 2;
    }
    try {
        FileAst file = parse_models(opt.input, source);
        std::set<std::string> known;
        std::vector<std::string> all_names;
        for (const auto &m : file.models) known.insert(m.name), all_names.push_back(m.name);
        for (const auto &n : opt.only)
            if (!known.count(n)) usage_error("no model named '" + n + "' in " + opt.input);
        // the registry (eom_models.c) lists every model's descriptor, which compiles in one real type
        if (!opt.real && !file.models.empty()) {
            auto type_of = [](const ModelAst &m) { return m.real.empty() ? std::string("double") : m.real; };
            const ModelAst &first = file.models.front();
            for (const auto &m : file.models)
                if (type_of(m) != type_of(first))
                    throw SourceError(m.pos, "model '" + m.name + "' is emitted in " + type_of(m) + " but model '" + first.name +
                                                 "' (line " + std::to_string(first.pos.line) + ") in " + type_of(first) +
                                                 ": the registry of one file compiles in one real type; give the models the "
                                                 "same real line, or eomgen --real");
        }

        Templates tpl;
        if (!opt.check) {  // --check writes nothing and needs no templates
            std::string dir = opt.templates, tried;
            if (dir.empty() && (dir = default_templates_dir(&tried)).empty()) {
                std::cerr << "eomgen: no templates directory (looked at " << tried << "); give --templates DIR\n";
                return 2;
            }
            tpl = load_templates(dir);
        }
        tpl.source_name = base_name(opt.input);
        tpl.real = opt.real;
        tpl.spelling = opt.spelling;
        tpl.piece_operations = opt.piece_operations;
        tpl.jac_x_form = opt.jac_x_form;
        tpl.digest_input += '\0' + tpl.source_name + '\0' + (tpl.real ? real_type_name(*tpl.real) : "") + '\0' +
                            std::to_string(static_cast<int>(opt.spelling)) + '\0' + std::to_string(opt.piece_operations) + '\0' +
                            std::to_string(static_cast<int>(opt.jac_x_form));
        GenerationCache cache(opt.check ? "" : opt.cache_dir);
        const std::string gen_digest = opt.cache_dir.empty() ? "" : generator_digest();

        std::vector<EmittedModel> emitted;
        std::vector<std::string> digests;
        for (const auto &ast : file.models) {
            bool selected = opt.only.empty() || std::find(opt.only.begin(), opt.only.end(), ast.name) != opt.only.end();
            if (!selected && !opt.check) continue;
            std::string digest = hex64(fnv1a64(ast.source_text + '\0' + tpl.digest_input + '\0' + gen_digest));
            if (cache.is_fresh(ast.name, digest, opt.out_dir)) continue;
            Stopwatch clock(opt.timings, ast.name);
            ExpectSummary proved;
            emitted.push_back(generate_model(ast, tpl, [&](const char *stage) { clock.lap(stage); }, &proved));
            if (opt.check && proved.lines)
                std::cout << ast.name << ": " << proved.lines << " expect line" << (proved.lines == 1 ? " holds (" : "s hold (")
                          << proved.by_simplification << " by simplification, " << proved.by_sampling
                          << " at random points)\n";
            digests.push_back(digest);
            if (opt.stats)
                for (const auto &s : emitted.back().stats)
                    std::cout << ast.name << " " << s.name << " " << s.operations << " operations " << s.stack_bytes
                              << " stack-bytes\n";
            if (opt.timings)
                for (const auto &s : emitted.back().stats)
                    std::cerr << ast.name << " emit:" << s.name << " " << s.seconds << " s\n";
        }
        if (opt.check) return 0;

        std::string registry = emit_registry(all_names, tpl);
        if (mkdir(opt.out_dir.c_str(), 0777) != 0 && errno != EEXIST) {
            std::cerr << "eomgen: cannot create the output directory " << opt.out_dir << ": " << std::strerror(errno) << "\n";
            return 2;
        }
        recover_output_dir(opt.out_dir);
        std::vector<std::pair<std::string, std::string>> files;
        for (const auto &e : emitted)
            for (const auto &f : e.files) files.push_back(f);
        files.push_back({"eom_models.c", registry});  // last: it names the models written before it
        commit_files(opt.out_dir, files);
        for (size_t i = 0; i < emitted.size(); ++i) cache.record(emitted[i].name, digests[i], emitted[i].files);
        if (opt.timings) {
            struct rusage usage;
            getrusage(RUSAGE_SELF, &usage);
            std::cerr << "peak memory " << usage.ru_maxrss / 1024.0 << " MiB\n";
        }
        return 0;
    } catch (const SourceError &e) {
        std::cerr << format_error(opt.input, e) << "\n";
        return 1;
    } catch (const std::exception &e) {
        std::cerr << "eomgen: " << e.what() << "\n";
        return 2;
    }
}

// The stages recurse as deep as the model's expressions (GiNaC, the derivation, the DAG): they run
// on a thread whose stack is kGeneratorStackBytes (kGeneratorSmallStackBytes where the address
// space limit refuses that), reserved but committed only as it is touched. The parser bounds the
// depth to what either stack holds (budget.h).
struct Job {
    std::function<int()> run;
    int status;
};

void *run_job(void *arg)
{
    Job *job = static_cast<Job *>(arg);
    job->status = job->run();
    return nullptr;
}

int on_generator_stack(std::function<int()> run)
{
    Job job{std::move(run), 2};
    int error = 0;
    for (const size_t bytes : {kGeneratorStackBytes, kGeneratorSmallStackBytes}) {
        pthread_attr_t attr;
        pthread_t thread;
        if ((error = pthread_attr_init(&attr)) != 0) break;
        if ((error = pthread_attr_setstacksize(&attr, bytes)) == 0) error = pthread_create(&thread, &attr, run_job, &job);
        pthread_attr_destroy(&attr);
        if (error == 0) {
            pthread_join(thread, nullptr);
            return job.status;
        }
    }
    std::cerr << "eomgen: cannot start the generator thread with a stack of " << (kGeneratorSmallStackBytes >> 20)
              << " MiB (" << std::strerror(error) << "): the address space limit (ulimit -v) is too small\n";
    return 2;
}

}  // namespace

int main(int argc, char **argv)
{
    if (argc > 1 && std::string(argv[1]) == "stability") return eomgen_stability_command(argc - 1, argv + 1);
    if (argc > 1 && std::string(argv[1]) == "erk-kernels") return eomgen_erk_kernels_command(argc - 1, argv + 1);
    // linearize derives the model as generation does, on the same stack
    if (argc > 1 && std::string(argv[1]) == "linearize")
        return on_generator_stack([&] { return eomgen_linearize_command(argc - 1, argv + 1); });
    if (argc > 1 && std::string(argv[1]) == "latex") return on_generator_stack([&] { return eomgen_latex_command(argc - 1, argv + 1); });
    const Options opt = parse_args(argc, argv);
    return on_generator_stack([&] { return generate(opt); });
}
