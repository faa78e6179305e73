// fuzz_generator.cpp - libFuzzer target: a model file through the lexer, the parser, the model
// builders, the derivation, the expect checks and the emission, as eomgen runs them.
//
// A finding is: a crash or sanitizer report; a std::exception that is not a SourceError (eomgen
// exits 2 with no position); a SourceError without a line and column; and, when EOM_FUZZ_CC names a
// C compiler, emitted C that does not compile with the strict flags every emitted file must pass.
// Each finding aborts, so libFuzzer keeps the input.
#include <pthread.h>
#include <stdint.h>
#include <stdlib.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <string>

#include "lang/budget.h"
#include "lang/parser.h"
#include "app/pipeline.h"

using namespace eomgen;

namespace {

[[noreturn]] void finding(const char *what, const std::string &detail)
{
    std::fprintf(stderr, "fuzz finding: %s: %s\n", what, detail.c_str());
    std::abort();
}

const Templates &templates()
{
    static const Templates t = [] {
        Templates tpl = load_templates(EOM_FUZZ_TEMPLATES);
        tpl.source_name = "fuzz.def";
        return tpl;
    }();
    return t;
}

// Writes the model's files to a fresh directory and compiles its source; a failure is a finding.
void compile_emitted(const EmittedModel &e, const char *cc)
{
    char dir[] = "/tmp/eomfuzz.XXXXXX";
    if (!mkdtemp(dir)) finding("mkdtemp failed", dir);
    std::string c_file, real_flag;
    for (const auto &f : e.files) {
        // a model emitted for float (its `real float` line) compiles only in a float build
        if (f.second.find("#if !defined(EOM_REAL_IS_FLOAT)") != std::string::npos) real_flag = " -DEOM_REAL_IS_FLOAT";
        std::ofstream(std::string(dir) + "/" + f.first, std::ios::binary) << f.second;
        if (f.first.size() > 2 && f.first.compare(f.first.size() - 2, 2, ".c") == 0) c_file = f.first;
    }
    const std::string cmd = std::string(cc) + " -std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wdouble-promotion" + real_flag + " -I" +
                            EOM_FUZZ_RUNTIME + " -fsyntax-only " + dir + "/" + c_file + " 2>&1";
    const int status = std::system(cmd.c_str());
    std::system((std::string("rm -rf ") + dir).c_str());
    if (status != 0) finding("emitted C does not compile", e.name);
}

void run(const std::string &source)
{
    try {
        FileAst file = parse_models("fuzz.def", source);
        const char *cc = std::getenv("EOM_FUZZ_CC");
        for (const auto &ast : file.models) {
            ExpectSummary proved;
            EmittedModel e = generate_model(ast, templates(), [](const char *) {}, &proved);
            if (cc && *cc) compile_emitted(e, cc);
        }
    } catch (const SourceError &e) {
        if (e.pos().line <= 0 || e.pos().col <= 0) finding("error without a position", e.what());
    } catch (const std::exception &e) {
        finding("exception other than a SourceError (eomgen would exit 2)", e.what());
    }
}

struct Input {
    const std::string *source;
};

void *run_on_thread(void *arg)
{
    run(*static_cast<Input *>(arg)->source);
    return nullptr;
}

}  // namespace

// Each input runs on a thread with eomgen's generator stack, so the depth the parser admits is
// judged against the stack eomgen gives it.
extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    const std::string source(reinterpret_cast<const char *>(data), size);
    Input in{&source};
    pthread_attr_t attr;
    pthread_t thread;
    if (pthread_attr_init(&attr) != 0 || pthread_attr_setstacksize(&attr, kGeneratorStackBytes) != 0 ||
        pthread_create(&thread, &attr, run_on_thread, &in) != 0)
        finding("cannot start the generator thread", "");
    pthread_join(thread, nullptr);
    pthread_attr_destroy(&attr);
    return 0;
}
