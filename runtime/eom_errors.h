/* eom_errors.h - names and meanings of the return codes of eom_model.h, and the formatter the
 * runtime writes its one-line messages with. */
#ifndef EOM_ERRORS_H
#define EOM_ERRORS_H

/* The code's enumerator name, "EOM_ERR_NONFINITE"; "EOM_ERR_UNKNOWN" for a code not in the list. */
const char *eom_error_name(int code);

/* A short lower-case explanation, "non-finite value"; "unknown error code" likewise. */
const char *eom_strerror(int code);

#include <stddef.h>

/* snprintf into buf (capacity len > 0), always NUL-terminated. Messages are allowed to be cut
 * short: a long model or file name must not turn into an error of its own. */
void eom_format_message(char *buf, size_t len, const char *fmt, ...);

#endif
