// latex_command.h - `eomgen latex [--model NAME] [-o FILE] MODELS.def`: the derived equations as
// a LaTeX document (latex_document.h).
#ifndef EOMGEN_LATEX_COMMAND_H
#define EOMGEN_LATEX_COMMAND_H

namespace eomgen {

// argv[0] is "latex". Returns the exit status: 0; 1 on an error in the model file
// (file:line:col: message); 2 on bad usage or an I/O error. Nothing is written on an error.
int eomgen_latex_command(int argc, char **argv);

}  // namespace eomgen

#endif
