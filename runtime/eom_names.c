/* eom_names.c - see eom_names.h. */
#include "eom_names.h"

#include <string.h>

int eom_name_index(const char *const *names, int n, const char *name)
{
    int i;
    if (names == NULL || name == NULL)
        return -1;
    for (i = 0; i < n; ++i)
        if (names[i] != NULL && strcmp(names[i], name) == 0)
            return i;
    return -1;
}

const char *eom_name_at(const char *const *names, int n, int i)
{
    if (names == NULL || i < 0 || i >= n || names[i] == NULL)
        return "?";
    return names[i];
}

void eom_name_list(const char *const *names, int n, char *buf, size_t len)
{
    static const char ellipsis[] = "...";
    size_t used = 0;
    int i;
    if (len == 0)
        return;
    buf[0] = '\0';
    if (n <= 0 || names == NULL) {
        strncat(buf, "(none)", len - 1);
        return;
    }
    for (i = 0; i < n; ++i) {
        const char *name = eom_name_at(names, n, i);
        size_t need = strlen(name) + (i > 0 ? 2u : 0u);
        /* Keep room for the ellipsis (or, after the last name, the NUL) so that a truncated list
         * says so. */
        size_t reserve = i == n - 1 ? 1u : sizeof ellipsis;
        if (used + need + reserve > len) {
            if (used + sizeof ellipsis <= len)
                strcat(buf, ellipsis);
            return;
        }
        if (i > 0)
            strcat(buf, ", ");
        strcat(buf, name);
        used += need;
    }
}
