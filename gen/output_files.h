// output_files.h - writing generated files safely, and the cache that skips unchanged models.
#ifndef EOMGEN_OUTPUT_FILES_H
#define EOMGEN_OUTPUT_FILES_H

#include <cstdint>
#include <map>
#include <string>

namespace eomgen {

uint64_t fnv1a64(const std::string &data, uint64_t seed = 0xcbf29ce484222325ULL);
std::string hex64(uint64_t v);

// Writes through a temporary file and rename(), and only when the content differs, so that an
// unchanged file keeps its timestamp and a crash never leaves a half-written file. Throws.
void write_if_changed(const std::string &path, const std::string &content);

bool read_whole_file(const std::string &path, std::string *out);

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
