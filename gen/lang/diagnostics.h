// diagnostics.h - source positions and the one error type every generator stage throws.
#ifndef EOMGEN_DIAGNOSTICS_H
#define EOMGEN_DIAGNOSTICS_H

#include <functional>
#include <stdexcept>
#include <string>

namespace eomgen {

struct SourcePos {
    int line = 0;  // 1-based; 0 means "no position" (a whole-file or whole-model error)
    int col = 0;   // 1-based, in characters of the line
};

// An error in the user's input, reported as file:line:col: message.
class SourceError : public std::runtime_error {
public:
    SourceError(SourcePos pos, const std::string &message)
        : std::runtime_error(message), pos_(pos) {}
    SourcePos pos() const { return pos_; }

private:
    SourcePos pos_;
};

std::string format_error(const std::string &file, const SourceError &e);

// The file name without its directories: what generated files and documents call the model file,
// the same wherever the checkout lies.
std::string base_name(const std::string &path);

// A subcommand's body, its errors reported as the generator reports them: a SourceError as
// file:line:col: message (status 1), any other exception as "eomgen <command>: what" (status 2).
int run_reporting_errors(const std::string &command, const std::string &input, const std::function<int()> &body);

}  // namespace eomgen

#endif
