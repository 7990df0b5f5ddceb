/* oiio_oracle.h -- the image module (OpenImageIO, image_oiio.so) opened
 * directly, as the oracle of the runners that check the core's own codecs
 * and comparison against it (test_png_decode, test_exr,
 * test_image_compare): its entries are called without image.c in
 * between. Test code only (a module that does not load fails the running
 * test through cmocka). */
#ifndef SCN_TEST_OIIO_ORACLE_H
#define SCN_TEST_OIIO_ORACLE_H

#include "image_module.h"

/* The module's table, loaded from SCENE_MODULE_DIR (else
 * build/lib/scene/modules) on the first call and kept. */
const struct scn_image_module *oiio_oracle(void);

/* Called first in every case that uses the oracle: skips the case (cmocka's
 * skip, before it allocates anything) when SCENE_TEST_IMAGE_MODULE_SKIP
 * gives a reason the module cannot be used here (tools/valgrind-unit.sh).
 * oiio_oracle() fails a case that did not call this. */
void oiio_oracle_required(void);

#endif
