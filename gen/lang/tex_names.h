// tex_names.h - the TeX spelling of a model's names, the one mapping every LaTeX printer uses
// (`eomgen latex`, `eomgen linearize --format latex`).
#ifndef EOMGEN_TEX_NAMES_H
#define EOMGEN_TEX_NAMES_H

#include <string>

namespace eomgen {

// A model name in TeX math: a Greek letter's name as its command (lambda -> \lambda, Omega ->
// \Omega), trailing digits and what follows the first '_' as a subscript (m_f -> m_{f}, I1 ->
// I_{1}, w_theta -> w_{\theta}), a `_dot` or `_ddot` ending as an accent (q_dot -> \dot{q}, theta_ddot -> \ddot{\theta}), other
// names of several letters upright (\mathrm{La}).
std::string latex_name(const std::string &name);

// der(name) in TeX: an accent over the name (x -> \dot{x}, q_dot -> \ddot{q}).
std::string latex_derivative(const std::string &name);

// Text for TeX's text mode: the characters TeX treats specially escaped (m_f -> m\_f).
std::string latex_text(const std::string &text);

}  // namespace eomgen

#endif
