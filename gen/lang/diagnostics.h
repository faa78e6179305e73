// diagnostics.h - source positions and the one error type every generator stage throws.
#ifndef EOMGEN_DIAGNOSTICS_H
#define EOMGEN_DIAGNOSTICS_H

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

}  // namespace eomgen

#endif
