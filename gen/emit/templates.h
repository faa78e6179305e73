// templates.h - fills the text files in templates/ with named values.
//
// `{{KEY}}` is replaced by the value of KEY; a line `{{#if KEY}}` ... `{{/if}}` keeps its lines only
// when KEY is set to a non-empty value (blocks nest). An unknown key is an error, so a renamed
// placeholder cannot silently print nothing.
#ifndef EOMGEN_TEMPLATES_H
#define EOMGEN_TEMPLATES_H

#include <functional>
#include <map>
#include <string>

namespace eomgen {

// std::less<> lets the filler look keys up by string_view, without copying them.
using TemplateValues = std::map<std::string, std::string, std::less<>>;

// Throws std::runtime_error naming the template and line on an unknown key or unbalanced block.
std::string fill_template(const std::string &name, const std::string &text, const TemplateValues &values);

}  // namespace eomgen

#endif
