/* user_element.c: where the driver's uel_ comes from: the PPCZ library linked
 * into ppcz-run, or a user's shared object loaded with --uel PLUGIN.so (as
 * Abaqus loads a user subroutine). */
#include "elements.h"

#include <dlfcn.h>
#include <string.h>

#include "ppcz_error.h"
#include "ppcz_uel.h"

int ppcz_user_element_library_open(const char *plugin, ppcz_user_element_library *library)
{
    memset(library, 0, sizeof *library);
    if (!plugin) {
        library->uel = uel_;
        library->last_error = ppcz_uel_last_error;
        return 0;
    }
    library->handle = dlopen(plugin, RTLD_NOW | RTLD_LOCAL);
    PPCZ_CHECK(library->handle, PPCZ_ERR_INPUT, "--uel %s: %s", plugin, dlerror());
    /* POSIX: a data pointer from dlsym converts to a function pointer */
    void *symbol = dlsym(library->handle, "uel_");
    if (!symbol) {
        dlclose(library->handle);
        library->handle = NULL;
        return PPCZ_FAIL(PPCZ_ERR_INPUT, "--uel %s: no symbol uel_ (a Fortran UEL compiled "
                         "with gfortran or ifort, or C with that name)", plugin);
    }
    memcpy(&library->uel, &symbol, sizeof symbol);
    void *error = dlsym(library->handle, "ppcz_uel_last_error");
    if (error)
        memcpy(&library->last_error, &error, sizeof error);
    return 0;
}

void ppcz_user_element_library_close(ppcz_user_element_library *library)
{
    if (!library)
        return;
    if (library->handle)
        dlclose(library->handle);
    memset(library, 0, sizeof *library);
}
