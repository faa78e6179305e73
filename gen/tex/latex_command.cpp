#include "tex/latex_command.h"

#include <algorithm>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "lang/diagnostics.h"
#include "lang/parser.h"
#include "output/output_files.h"
#include "tex/latex_document.h"

namespace eomgen {

namespace {

const char *const kUsage =
    "usage: eomgen latex [--model NAME ...] [-o FILE] [--name-above N] MODELS.def\n"
    "\n"
    "Derives the models of MODELS.def and writes their equations as a LaTeX document (amsmath and\n"
    "geometry, both in texlive-latex-base): per mechanical model the states and parameters, the\n"
    "mass matrix M (its lower triangle), f, the kinematic differential equations of Kane models,\n"
    "the generalized active forces, the energies T and U, the outputs, and the linearization at\n"
    "the model's operating_point; per explicit ODE model its der() equations and outputs\n"
    "(docs/latex.md).\n"
    "\n"
    "options:\n"
    "  --model NAME   only this model (repeatable; default: every model, in the file's order)\n"
    "  -o FILE        write the document to FILE (default: standard output)\n"
    "  --name-above N name the shared subexpressions (chi_k) of an entry whose text would hold\n"
    "                 more than N nodes (default 1500)\n"
    "  -h, --help     this text\n"
    "\n"
    "Exit status: 0; 1 on an error in the model file (file:line:col: message); 2 on bad usage or\n"
    "an I/O error. Nothing is written on an error.\n";

[[noreturn]] void usage_error(const std::string &msg)
{
    std::cerr << "eomgen latex: " << msg << "\n(see eomgen latex --help)\n";
    std::exit(2);
}

struct Options {
    std::string input, output;
    std::vector<std::string> only;
    LatexOptions latex;
};

Options parse_args(int argc, char **argv)
{
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= argc) usage_error("option " + a + " needs a value");
            return argv[++i];
        };
        if (a == "-h" || a == "--help") {
            std::cout << kUsage;
            std::exit(0);
        } else if (a == "--model") {
            o.only.push_back(value());
        } else if (a == "-o") {
            o.output = value();
        } else if (a == "--name-above") {
            const std::string n = value();
            const bool digits = !n.empty() && n.size() <= 7 && n.find_first_not_of("0123456789") == std::string::npos;
            if (!digits) usage_error("--name-above takes a whole number, not '" + n + "'");
            o.latex.named_above = std::stol(n);
        } else if (!a.empty() && a[0] == '-') {
            usage_error("unknown option '" + a + "'");
        } else if (o.input.empty()) {
            o.input = a;
        } else {
            usage_error("more than one model file given");
        }
    }
    if (o.input.empty()) usage_error("no model file given");
    return o;
}

int run(const Options &opt)
{
    std::string source;
    if (!read_whole_file(opt.input, &source)) {
        std::cerr << opt.input << ": cannot read the model file\n";
        return 2;
    }
    return run_reporting_errors("latex", opt.input, [&] {
        const FileAst file = parse_models(opt.input, source);
        for (const auto &n : opt.only)
            if (std::none_of(file.models.begin(), file.models.end(), [&](const ModelAst &m) { return m.name == n; }))
                usage_error("no model named '" + n + "' in " + opt.input);
        std::vector<std::unique_ptr<DerivedModel>> derived;
        std::vector<const DerivedModel *> models;
        for (const auto &ast : file.models) {
            if (!opt.only.empty() && std::find(opt.only.begin(), opt.only.end(), ast.name) == opt.only.end()) continue;
            derived.push_back(std::make_unique<DerivedModel>(derive_for_analysis(ast)));
            models.push_back(derived.back().get());
        }
        const std::string doc = latex_document(models, base_name(opt.input), opt.latex);
        if (opt.output.empty())
            std::cout << doc;
        else
            write_if_changed(opt.output, doc);
        return 0;
    });
}

}  // namespace

int eomgen_latex_command(int argc, char **argv) { return run(parse_args(argc, argv)); }

}  // namespace eomgen
