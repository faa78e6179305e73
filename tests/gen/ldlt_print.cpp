// ldlt_print.cpp - writes the C file of ldlt_test.c's cases: the bodies of <model>_factor and
// <model>_solve (gen/emit/ldlt.h) for n = 1..12, straight-line and loops, wrapped in functions as
// templates/model.c.in wraps them, and a table of them (ldlt_cases.h).
#include <iostream>
#include <string>

#include "emit/ldlt.h"

int main()
{
    using eomgen::LdltForm;
    const int kMax = 12;
    const eomgen::PrintContext ctx(eomgen::RealType::Double);
    std::string table;
    std::cout << "/* written by tests/gen/ldlt_print.cpp */\n#include \"eom_model.h\"\n#include \"ldlt_cases.h\"\n\n";
    for (int n = 1; n <= kMax; ++n) {
        std::cout << "enum { N" << n << "_NSPEEDS = " << n << " };\n\n";
        for (LdltForm form : {LdltForm::StraightLine, LdltForm::Loops}) {
            const std::string name = std::string(form == LdltForm::Loops ? "loops" : "straight") + std::to_string(n);
            const std::string size = "N" + std::to_string(n) + "_NSPEEDS";
            std::cout << "static int " << name << "_factor(double *M)\n{\n"
                      << eomgen::ldlt_factor_body(n, form, size, ctx) << "\n}\n\n"
                      << "static void " << name << "_solve(const double *L, double *b)\n{\n"
                      << eomgen::ldlt_solve_body(n, form, size, ctx) << "\n}\n\n";
            table += "    {" + std::to_string(n) + ", \"" + (form == LdltForm::Loops ? "loops" : "straight-line") +
                     "\", " + name + "_factor, " + name + "_solve},\n";
        }
    }
    std::cout << "const ldlt_case ldlt_cases[] = {\n" << table << "};\nconst int ldlt_case_count = " << 2 * kMax << ";\n";
    return 0;
}
