// tableau_file.h - reads runtime/tableaus.txt, the one definition of the runtime's Runge-Kutta
// coefficients, in exact arithmetic. Its readers: the stability command (exact R(z)) and the
// explicit-kernel printer (constant-coefficient step code).
#ifndef EOMGEN_TABLEAU_FILE_H
#define EOMGEN_TABLEAU_FILE_H

#include <ginac/ginac.h>

#include <string>
#include <vector>

struct Tableau {
    std::string name;
    int stages = 0, order = 0, order_hat = 0;
    std::vector<GiNaC::ex> a, b, c; // a row-major, stages x stages
    std::vector<GiNaC::ex> bhat;    // embedded solution (empty: none)
    std::vector<GiNaC::ex> bhat2;   // a second embedded solution (DOP853's 3rd-order estimator)
    // further coefficient arrays (`data NAME ...`), in the order of their first line
    std::vector<std::pair<std::string, std::vector<GiNaC::ex>>> data;
};

// The runtime's tableau file, where the build puts it (else relative to the project root).
#ifndef EOM_TABLEAUS_DEFAULT
#define EOM_TABLEAUS_DEFAULT "runtime/tableaus.txt"
#endif

// Appends the file's methods to out and returns 0. Prints on stderr and returns 2 if the file
// cannot be opened (an I/O error), 1 with `file:line: message` for an error in its text: the
// exit statuses of the commands that read it.
int read_tableaus(const std::string &path, std::vector<Tableau> &out);

// The double nearest to an exact coefficient (40 digits from GiNaC, rounded once by strtod), and
// it as a C literal of the runtime's real type: EOM_LIT(0.5), -EOM_LIT(0.25) (eom_config.h).
double nearest_double(const GiNaC::ex &v);
std::string c_literal(double v);

#endif
