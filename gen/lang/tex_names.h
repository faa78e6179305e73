// tex_names.h - the TeX spelling of a model's names, the one mapping every LaTeX printer uses
// (`eomgen latex`, `eomgen linearize --format latex`).
#ifndef EOMGEN_TEX_NAMES_H
#define EOMGEN_TEX_NAMES_H

#include <string>

namespace eomgen {

// A model name in TeX math: a Greek letter's name as its command (lambda -> \lambda, Omega ->
// \Omega), trailing digits and what follows the first '_' as a subscript (m_f -> m_{f}, I1 ->
// I_{1}, w_theta -> w_{\theta}, W0_1 -> W_{0,1}), a `_dot` or `_ddot` ending as an accent on the
// letter (q_dot -> \dot{q}, theta_ddot -> \ddot{\theta}, q1_dot -> \dot{q}_{1}), other names of
// several letters upright (\mathrm{La}).
std::string latex_name(const std::string &name);

// der(name) in TeX: the name's rate, name_dot (x -> \dot{x}, q_dot -> \ddot{q}).
std::string latex_derivative(const std::string &name);

// Text for TeX's text mode: the characters TeX treats specially escaped (m_f -> m\_f).
std::string latex_text(const std::string &text);

}  // namespace eomgen

#endif
