// Unit test of the template filler (gen/templates.*): line handling at the edges that the shipped
// templates do not exercise (no final newline, CRLF, blank lines, empty text), placeholders, nested
// {{#if}} blocks, values' trailing newlines, and the errors with their line numbers. Expected
// outputs are written out by hand from the rules in gen/templates.h.
#include "emit/templates.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace {

int failures = 0;

void expect_fill(const char *what, const std::string &text, const eomgen::TemplateValues &v, const std::string &want)
{
    std::string got;
    try {
        got = eomgen::fill_template("t.in", text, v);
    } catch (const std::exception &e) {
        std::printf("FAIL %s: threw '%s'\n", what, e.what());
        ++failures;
        return;
    }
    if (got != want) {
        std::printf("FAIL %s:\n--- want ---\n%s\n--- got ---\n%s\n", what, want.c_str(), got.c_str());
        ++failures;
    }
}

void expect_error(const char *what, const std::string &text, const eomgen::TemplateValues &v, const std::string &want)
{
    try {
        std::string got = eomgen::fill_template("t.in", text, v);
        std::printf("FAIL %s: no error, output '%s'\n", what, got.c_str());
        ++failures;
    } catch (const std::runtime_error &e) {
        if (want != e.what()) {
            std::printf("FAIL %s: message '%s', want '%s'\n", what, e.what(), want.c_str());
            ++failures;
        }
    }
}

}  // namespace

int main()
{
    const eomgen::TemplateValues v = {
        {"NAME", "pend"}, {"BODY", "    x = 1;\n    y = 2;\n\n"}, {"ON", "1"}, {"OFF", ""}, {"EMPTY", ""}};

    expect_fill("empty text", "", v, "");
    expect_fill("no placeholder", "a\nb\n", v, "a\nb\n");
    expect_fill("no final newline", "a\nb", v, "a\nb\n");
    expect_fill("blank lines kept", "a\n\n\nb\n", v, "a\n\n\nb\n");
    expect_fill("blank last line", "a\n\n", v, "a\n\n");
    expect_fill("CRLF kept in text lines", "a {{NAME}}\r\nb\r\n", v, "a pend\r\nb\r\n");
    expect_fill("several placeholders, spaces inside braces", "{{NAME}}_{{ NAME }}({{EMPTY}})\n", v, "pend_pend()\n");
    expect_fill("value's trailing newlines end at the line break", "{\n{{BODY}}\n}\n", v, "{\n    x = 1;\n    y = 2;\n}\n");
    expect_fill("if on", "a\n{{#if ON}}\nb {{NAME}}\n{{/if}}\nc\n", v, "a\nb pend\nc\n");
    expect_fill("if off", "a\n{{#if OFF}}\nb\n{{/if}}\nc\n", v, "a\nc\n");
    expect_fill("indented directives, CRLF after them", "  {{#if ON}}\r\n  {{#if OFF}}\r\nx\r\n  {{/if}}\r\ny\r\n{{/if}}\r\n", v, "y\r\n");
    expect_fill("nested: inner on inside outer off", "{{#if OFF}}\n{{#if ON}}\nz\n{{/if}}\n{{/if}}\nw\n", v, "w\n");
    expect_fill("unknown key inside a false block is not looked up", "{{#if OFF}}\n{{NOPE}}\n{{/if}}\n", v, "");

    expect_error("unknown placeholder", "a\nb {{NOPE}}\n", v, "template t.in:2: unknown placeholder 'NOPE'");
    expect_error("unknown if key", "{{#if NOPE}}\n{{/if}}\n", v, "template t.in:1: unknown placeholder 'NOPE'");
    expect_error("unclosed braces", "a\n\nb {{NAME\n", v, "template t.in:3: '{{' without '}}'");
    expect_error("stray endif", "a\n{{/if}}\n", v, "template t.in:2: {{/if}} without {{#if}}");
    expect_error("unclosed if names the last line", "{{#if ON}}\na\nb\n", v, "template t.in:3: {{#if}} without {{/if}}");

    if (failures == 0) std::printf("fill_template: all cases hold\n");
    return failures == 0 ? 0 : 1;
}
