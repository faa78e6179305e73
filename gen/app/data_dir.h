// data_dir.h - where eomgen finds its templates when no --templates is given.
#ifndef EOMGEN_DATA_DIR_H
#define EOMGEN_DATA_DIR_H

#include <string>

namespace eomgen {

// An installed eomgen reads the templates installed with it, found from its own location
// (/proc/self/exe) through EOM_TEMPLATES_FROM_BINDIR, the install layout's path from the binary's
// directory to them (../share/eomgen/templates by default): a prefix that is moved, or staged
// with DESTDIR, still finds its own. A binary without that directory beside it (the one in the
// build tree) reads the source tree's templates/ (EOM_SOURCE_TEMPLATES). Returns the first that
// is a directory, or "" when neither is; *tried lists the places looked at.
std::string default_templates_dir(std::string *tried);

}  // namespace eomgen

#endif
