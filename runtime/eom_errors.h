/* eom_errors.h - names and meanings of the return codes of eom_model.h, for messages. */
#ifndef EOM_ERRORS_H
#define EOM_ERRORS_H

/* The code's enumerator name, "EOM_ERR_NONFINITE"; "EOM_ERR_UNKNOWN" for a code not in the list. */
const char *eom_error_name(int code);

/* A short lower-case explanation, "non-finite value"; "unknown error code" likewise. */
const char *eom_strerror(int code);

#endif
