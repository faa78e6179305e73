// output_files.h - writing generated files safely, and the cache that skips unchanged models.
#ifndef EOMGEN_OUTPUT_FILES_H
#define EOMGEN_OUTPUT_FILES_H

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace eomgen {

uint64_t fnv1a64(const std::string &data, uint64_t seed = 0xcbf29ce484222325ULL);
std::string hex64(uint64_t v);

// Writes through a temporary file and rename(), and only when the content differs, so that an
// unchanged file keeps its timestamp and a crash never leaves a half-written file. Throws.
void write_if_changed(const std::string &path, const std::string &content);

bool read_whole_file(const std::string &path, std::string *out);

// Replaces the files of one generation in dir all together (file name -> content, in the order
// given; the registry last). Every changed file is first written in full to <name>.eomgen-tmp.<pid>;
// only when all are written does a journal (.eomgen-journal.<pid>) list them, and they are renamed
// over the old ones. A run killed before the journal leaves every old file; one killed after it
// is completed by the next call (recover_output_dir), so each file is always the complete old or
// the complete new version. Unchanged files keep their timestamps. Throws std::runtime_error,
// having removed its temporaries and left every old file.
void commit_files(const std::string &dir, const std::vector<std::pair<std::string, std::string>> &files);

// Finishes the commit of a killed run (its journal names the temporaries to rename) and removes
// the temporaries a killed run left behind. Only the files of processes that no longer run are
// touched: a concurrent eomgen keeps its own.
void recover_output_dir(const std::string &dir);

// Per-model record in the cache directory: the input digest the files were generated from and the
// digest of each file as written. A model is fresh when both still match.
class GenerationCache {
public:
    explicit GenerationCache(std::string dir) : dir_(std::move(dir)) {}
    bool enabled() const { return !dir_.empty(); }
    bool is_fresh(const std::string &model, const std::string &input_digest, const std::string &out_dir) const;
    void record(const std::string &model, const std::string &input_digest,
                const std::map<std::string, std::string> &files) const;

private:
    std::string dir_;
};

}  // namespace eomgen

#endif
