#include "output_files.h"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>

namespace eomgen {

uint64_t fnv1a64(const std::string &data, uint64_t h)
{
    for (unsigned char c : data) {
        h ^= c;
        h *= 0x100000001b3ULL;
    }
    return h;
}

std::string hex64(uint64_t v)
{
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

bool read_whole_file(const std::string &path, std::string *out)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    *out = ss.str();
    return true;
}

void write_if_changed(const std::string &path, const std::string &content)
{
    std::string old;
    if (read_whole_file(path, &old) && old == content) return;
    std::string tmp = path + ".tmp." + std::to_string(getpid());
    {
        std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
        if (!out) throw std::runtime_error("cannot write " + tmp);
        out << content;
        out.flush();
        if (!out) {
            std::remove(tmp.c_str());
            throw std::runtime_error("cannot write " + tmp);
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        std::remove(tmp.c_str());
        throw std::runtime_error("cannot replace " + path);
    }
}

bool GenerationCache::is_fresh(const std::string &model, const std::string &digest, const std::string &out_dir) const
{
    if (!enabled()) return false;
    std::string record;
    if (!read_whole_file(dir_ + "/" + model + ".key", &record)) return false;
    std::istringstream in(record);
    std::string recorded_digest;
    if (!(in >> recorded_digest) || recorded_digest != digest) return false;
    std::string file, file_digest;
    int files = 0;
    while (in >> file >> file_digest) {
        std::string content;
        if (!read_whole_file(out_dir + "/" + file, &content) || hex64(fnv1a64(content)) != file_digest) return false;
        ++files;
    }
    return files > 0;
}

void GenerationCache::record(const std::string &model, const std::string &digest,
                             const std::map<std::string, std::string> &files) const
{
    if (!enabled()) return;
    mkdir(dir_.c_str(), 0777);  // an existing directory is fine; a real failure shows in the write
    std::string record = digest + "\n";
    for (const auto &f : files) record += f.first + " " + hex64(fnv1a64(f.second)) + "\n";
    write_if_changed(dir_ + "/" + model + ".key", record);
}

}  // namespace eomgen
