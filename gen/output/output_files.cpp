#include "output/output_files.h"

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <dirent.h>
#include <fcntl.h>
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

namespace {
// The suffix of eomgen's temporaries and journals, before the pid: distinctive, so that recovery
// removes no file eomgen did not make.
const char kTmp[] = ".eomgen-tmp.";
const char kJournal[] = ".eomgen-journal.";
}  // namespace

void write_if_changed(const std::string &path, const std::string &content)
{
    std::string old;
    if (read_whole_file(path, &old) && old == content) return;
    std::string tmp = path + kTmp + std::to_string(getpid());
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

namespace {

std::string pid_suffix() { return std::to_string(getpid()); }

// True when text ends in ".eomgen-tmp.<pid>" or is ".eomgen-journal.<pid>" for a pid no process
// has (a process of this PID namespace: an output directory shared across namespaces is not
// supported).
bool dead_pid_suffix(const std::string &name, const std::string &marker, size_t *digits_at)
{
    size_t at = name.rfind(marker);
    if (at == std::string::npos) return false;
    std::string digits = name.substr(at + marker.size());
    if (digits.empty() || digits.size() > 9 || digits.find_first_not_of("0123456789") != std::string::npos) return false;
    const long pid = std::stol(digits);
    if (pid <= 0 || pid == getpid() || (kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM)) return false;
    *digits_at = at;
    return true;
}

std::vector<std::string> list_dir(const std::string &dir)
{
    std::vector<std::string> names;
    DIR *d = opendir(dir.c_str());
    if (!d) return names;
    while (const dirent *e = readdir(d)) names.push_back(e->d_name);
    closedir(d);
    return names;
}

// Writes content to path in full and flushes it to the disk; false (and no file) on failure.
bool write_durably(const std::string &path, const std::string &content)
{
    int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd < 0) return false;
    size_t done = 0;
    while (done < content.size()) {
        ssize_t n = write(fd, content.data() + done, content.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) break;
        done += static_cast<size_t>(n);
    }
    bool ok = done == content.size() && fsync(fd) == 0;
    ok = close(fd) == 0 && ok;
    if (!ok) std::remove(path.c_str());
    return ok;
}

void sync_dir(const std::string &dir)
{
    int fd = open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    fsync(fd);
    close(fd);
}

void replay_journal(const std::string &dir, const std::string &journal, const std::string &pid)
{
    std::string list;
    if (read_whole_file(dir + "/" + journal, &list)) {
        std::istringstream in(list);
        std::string name;
        while (std::getline(in, name)) {
            std::string tmp = dir + "/" + name + kTmp + pid;
            if (access(tmp.c_str(), F_OK) == 0) std::rename(tmp.c_str(), (dir + "/" + name).c_str());
        }
        sync_dir(dir);
    }
    std::remove((dir + "/" + journal).c_str());
}

}  // namespace

void recover_output_dir(const std::string &dir)
{
    size_t at;
    for (const auto &name : list_dir(dir))
        if (name.compare(0, sizeof kJournal - 1, kJournal) == 0 && dead_pid_suffix(name, kJournal, &at))
            replay_journal(dir, name, name.substr(at + sizeof kJournal - 1));
    for (const auto &name : list_dir(dir))
        if (dead_pid_suffix(name, kTmp, &at)) std::remove((dir + "/" + name).c_str());
}

void commit_files(const std::string &dir, const std::vector<std::pair<std::string, std::string>> &files)
{
    const std::string pid = pid_suffix();
    std::vector<std::string> changed;
    auto discard = [&]() {
        for (const auto &name : changed) std::remove((dir + "/" + name + kTmp + pid).c_str());
    };
    for (const auto &f : files) {
        std::string old;
        if (read_whole_file(dir + "/" + f.first, &old) && old == f.second) continue;
        if (!write_durably(dir + "/" + f.first + kTmp + pid, f.second)) {
            const std::string why = std::strerror(errno);
            discard();
            throw std::runtime_error("cannot write " + dir + "/" + f.first + kTmp + pid + ": " + why);
        }
        changed.push_back(f.first);
    }
    if (changed.empty()) return;
    std::string list;
    for (const auto &name : changed) list += name + "\n";
    const std::string journal = dir + "/" + kJournal + pid;
    const std::string journal_tmp = dir + "/" + kJournal + "pending" + kTmp + pid;
    if (!write_durably(journal_tmp, list) || std::rename(journal_tmp.c_str(), journal.c_str()) != 0) {
        const std::string why = std::strerror(errno);
        std::remove(journal_tmp.c_str());
        discard();
        throw std::runtime_error("cannot write the journal " + journal + ": " + why);
    }
    sync_dir(dir);
    // From here on the new generation is decided: a failed rename is finished by the next run.
    for (const auto &name : changed)
        if (std::rename((dir + "/" + name + kTmp + pid).c_str(), (dir + "/" + name).c_str()) != 0)
            throw std::runtime_error("cannot replace " + dir + "/" + name + ": " + std::strerror(errno) +
                                     " (the next run completes the replacement)");
    sync_dir(dir);
    std::remove(journal.c_str());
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
