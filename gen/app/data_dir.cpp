#include "app/data_dir.h"

#include <sys/stat.h>
#include <unistd.h>

#include <vector>

#ifndef EOM_TEMPLATES_FROM_BINDIR
#define EOM_TEMPLATES_FROM_BINDIR "../share/eomgen/templates"
#endif
#ifndef EOM_SOURCE_TEMPLATES
#define EOM_SOURCE_TEMPLATES "templates"
#endif

namespace eomgen {

namespace {

bool is_directory(const std::string &path)
{
    struct stat st;
    return stat(path.c_str(), &st) == 0 && S_ISDIR(st.st_mode);
}

// The directory of the running binary, "" when /proc/self/exe cannot be read.
std::string own_directory()
{
    std::vector<char> buf(4096);
    const ssize_t n = readlink("/proc/self/exe", buf.data(), buf.size());
    if (n <= 0 || static_cast<size_t>(n) >= buf.size()) return "";
    const std::string exe(buf.data(), static_cast<size_t>(n));
    const size_t slash = exe.find_last_of('/');
    return slash == std::string::npos ? "" : exe.substr(0, slash);
}

}  // namespace

std::string default_templates_dir(std::string *tried)
{
    std::vector<std::string> candidates;
    const std::string bindir = own_directory();
    if (!bindir.empty()) candidates.push_back(bindir + "/" + EOM_TEMPLATES_FROM_BINDIR);
    candidates.push_back(EOM_SOURCE_TEMPLATES);
    tried->clear();
    for (const auto &dir : candidates) {
        if (is_directory(dir)) return dir;
        *tried += (tried->empty() ? "" : ", ") + dir;
    }
    return "";
}

}  // namespace eomgen
