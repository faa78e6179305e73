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
};

// The runtime's tableau file, where the build puts it (else relative to the project root).
#ifndef EOM_TABLEAUS_DEFAULT
#define EOM_TABLEAUS_DEFAULT "runtime/tableaus.txt"
#endif

// Appends the file's methods to out. On failure prints `file:line: message` on stderr and
// returns false.
bool read_tableaus(const std::string &path, std::vector<Tableau> &out);

#endif
