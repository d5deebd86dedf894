/* ppcz_path.c: the check of an output's path (see ppcz_path.h). */
#include "ppcz_path.h"

#include <sys/stat.h>

#include "ppcz_error.h"

int ppcz_path_check_output(const char *path, const char *what)
{
    struct stat st;
    PPCZ_CHECK(stat(path, &st) != 0 || S_ISREG(st.st_mode), PPCZ_ERR_IO,
               "%s exists and is not a regular file: give the %s another name", path, what);
    return 0;
}
