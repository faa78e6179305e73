// pipeline.h - one model from its syntax to its emitted text: model -> derivation -> expects ->
// emission, the stages eomgen and the fuzz target (fuzz/) run alike.
#ifndef EOMGEN_PIPELINE_H
#define EOMGEN_PIPELINE_H

#include <functional>

#include "lang/ast.h"
#include "emit/emit.h"
#include "check/expects.h"

namespace eomgen {

// lap(stage) is called as each stage ends; *proved receives what the expect lines proved.
// Throws SourceError for an error in the model.
EmittedModel generate_model(const ModelAst &ast, const Templates &tpl, const std::function<void(const char *)> &lap,
                            ExpectSummary *proved);

}  // namespace eomgen

#endif
