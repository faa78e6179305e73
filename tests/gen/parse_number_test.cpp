// parse_number_test.cpp - numeric literals of the model language read exactly (gen/scope.cpp):
// each against the rational it spells, including digit strings longer than a machine integer.
#include "symbolic/scope.h"

#include <cstdio>
#include <sstream>
#include <string>

namespace {

int failures = 0;

std::string str(const GiNaC::numeric &v)
{
    std::ostringstream os;
    os << v;
    return os.str();
}

GiNaC::numeric ten_to(int k) { return GiNaC::numeric(10).power(k); }

void expect_value(const std::string &text, const GiNaC::numeric &exact)
{
    const GiNaC::numeric got = eomgen::parse_number(text);
    if (got != exact) {
        std::printf("parse_number(\"%s\") = %s, expected %s\n", text.c_str(), str(got).c_str(),
                    str(exact).c_str());
        ++failures;
    }
}

}  // namespace

int main()
{
    using GiNaC::numeric;
    expect_value("0", 0);
    expect_value("7", 7);
    expect_value("9.81", numeric(981, 100));
    expect_value("0.1", numeric(1, 10));
    expect_value("2e-3", numeric(1, 500));
    expect_value("1E5", 100000);
    expect_value("1e+2", 100);
    expect_value("007.50", numeric(15, 2));
    expect_value("0.000000000000000000000000000001", ten_to(-30));
    // 18 digits (one chunk), 19 (two), 37 (three); and a fraction over three chunks
    expect_value("123456789012345678", numeric("123456789012345678"));
    expect_value("1234567890123456789", numeric("1234567890123456789"));
    expect_value("9999999999999999999999999999999999999", ten_to(37) - 1);
    expect_value("123456789012345678901234567890.5e-3",
                 numeric("1234567890123456789012345678905") / ten_to(4));
    if (failures == 0) std::printf("parse_number: all checks passed\n");
    return failures == 0 ? 0 : 1;
}
