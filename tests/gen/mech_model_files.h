// mech_model_files.h - the mechanical models of the model files named on a test's command line.
#ifndef EOMGEN_TESTS_MECH_MODEL_FILES_H
#define EOMGEN_TESTS_MECH_MODEL_FILES_H

#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>

#include "lang/parser.h"

// Calls check(m) for every mechanical model of the files argv[first], ..., argv[argc - 1], in
// their order. Returns the number of models, or -1 after printing the error where a file does
// not parse, a model does not build or check throws.
template <class Check>
int for_each_mech_model(int argc, char **argv, int first, Check check)
{
    int models = 0;
    try {
        for (int a = first; a < argc; ++a) {
            std::ifstream in(argv[a]);
            std::stringstream text;
            text << in.rdbuf();
            const eomgen::FileAst file = eomgen::parse_models(argv[a], text.str());
            for (const auto &ast : file.models) {
                if (!eomgen::is_mechanical(ast)) continue;
                check(eomgen::build_mech_model(ast));
                ++models;
            }
        }
    } catch (const eomgen::SourceError &e) {
        std::printf("%s\n", e.what());
        return -1;
    } catch (const std::exception &e) {
        std::printf("error: %s\n", e.what());
        return -1;
    }
    if (models == 0) std::printf("no mechanical model\n");
    return models;
}

#endif
