/* hdf5_write.h: the HDF5 writers results_hdf5.c defines and restart.c
 * shares: a dataset of `rank` dimensions, a scalar attribute.  0 or a
 * PPCZ_ERR_IO naming what could not be written. */
#ifndef PPCZ_HDF5_WRITE_H
#define PPCZ_HDF5_WRITE_H

#include <hdf5.h>

int hdf5_write_dataset(hid_t where, const char *name, hid_t type, int rank, const hsize_t *dims,
                       const void *data, const char *path);
int hdf5_write_attribute(hid_t where, const char *name, hid_t type, const void *value);

#endif
