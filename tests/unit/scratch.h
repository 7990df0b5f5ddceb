/* scratch.h -- the unit tests' scratch folders and files: the few helpers
 * that several cmocka runners need around a temporary folder, in one place.
 * Test code only (it fails the running test through cmocka). */
#ifndef SCN_TEST_SCRATCH_H
#define SCN_TEST_SCRATCH_H

#include <stddef.h>

/* Makes a new folder $TMPDIR/TAG.XXXXXX (else under /tmp) into dir, of
 * size bytes; 0, or -1 when it cannot (a setup can report that). */
int scratch_make_dir(char *dir, size_t size, const char *tag);

/* "DIR/NAME" in a buffer of its own, valid until the next call. */
const char *scratch_join(const char *dir, const char *name);

/* Removes dir and everything below it (files and folders, links not
 * followed). Returns rmdir's result for dir itself: 0, or -1 when it could
 * not be removed (a teardown can report that). */
int scratch_remove_tree(const char *dir);

/* Writes text to path, replacing it; a file that cannot be written fails
 * the running test. */
void scratch_write_text(const char *path, const char *text);

/* Prints path's lines through cmocka's print_message, each after "  | ",
 * so a failing test shows the log of the command it ran. A missing file
 * prints nothing. */
void scratch_print_file(const char *path);

#endif
