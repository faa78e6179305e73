// ldlt_forms.cpp - prints the bodies of <model>_factor and <model>_solve for n speeds in either form
// (gen/emit/ldlt.h), for bench/ldlt_bench.sh, which puts them into an emitted model.
//   bench_ldlt_forms N straight|loops SIZE      (SIZE: the C spelling of n, e.g. TOP_NSPEEDS)
// Prints the factor body, a line "@@", the solve body.
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "emit/ldlt.h"

int main(int argc, char **argv)
{
    const int n = argc == 4 ? std::atoi(argv[1]) : 0;
    if (n < 1 || (std::strcmp(argv[2], "straight") != 0 && std::strcmp(argv[2], "loops") != 0)) {
        std::fprintf(stderr, "usage: bench_ldlt_forms N straight|loops SIZE\n");
        return 2;
    }
    const eomgen::LdltForm form = std::strcmp(argv[2], "loops") == 0 ? eomgen::LdltForm::Loops : eomgen::LdltForm::StraightLine;
    const eomgen::PrintContext ctx(eomgen::RealType::Double);
    std::printf("%s\n@@\n%s\n", eomgen::ldlt_factor_body(n, form, argv[3], ctx).c_str(),
                eomgen::ldlt_solve_body(n, form, argv[3], ctx).c_str());
    return 0;
}
