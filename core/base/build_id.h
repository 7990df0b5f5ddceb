/* build_id.h -- the object a function lives in: its identity, the GNU
 * build-id (the linker's NT_GNU_BUILD_ID note, a hash of the linked
 * object's contents) of the executable or shared object holding a given
 * function. Two builds whose code differs in any byte have different ids,
 * so the texture cache (texcache.h) files generated pixels under the id of
 * the generator that made them and never serves them to another build.
 */
#ifndef SCN_BUILD_ID_H
#define SCN_BUILD_ID_H

#include <stddef.h>

/* The longest id kept: ld's default (sha1) is 20 bytes, --build-id=0x...
 * may give more; an id longer than this counts as none. */
#define SCN_BUILD_ID_MAX 64

/* The build-id of the loaded object whose code holds address code (a
 * function's address), copied into id; its length, or 0 when the object
 * has no build-id note (linked with --build-id=none) or cannot be found. */
size_t scn_build_id_of(const void *code, unsigned char id[SCN_BUILD_ID_MAX]);

/* The folder of the shared object whose code holds address code, with
 * symbolic links resolved (libscene.so.0.15 -> the real file's folder),
 * into dir; 0, or -1 when the address lies in the executable itself (the
 * archive linked in) or in no object, or the path does not fit. This is
 * how libscene.so finds its lib/scene beside itself whatever program has
 * loaded it (session.c, scn_libdir). */
int scn_object_dir(const void *code, char *dir, size_t size);

#endif /* SCN_BUILD_ID_H */
