/* eom_names.h - look-ups in the name tables of a model descriptor. */
#ifndef EOM_NAMES_H
#define EOM_NAMES_H

#include <stddef.h>

/* Index of name among the n entries of names, or -1 (also when names is NULL). */
int eom_name_index(const char *const *names, int n, const char *name);

/* Writes the n names separated by ", " into buf (capacity len, always NUL-terminated when len > 0),
 * ending in "..." when they do not fit; "(none)" when n is 0. */
void eom_name_list(const char *const *names, int n, char *buf, size_t len);

/* The name of entry i, or "?" when the table is NULL or i is out of range (for messages only). */
const char *eom_name_at(const char *const *names, int n, int i);

#endif
