/* plugin_share.h -- effect libraries kept loaded for the scenes of a batch
 * (`scene render a.json b.json -o DIR/`): the share holds one dlopen()
 * reference per library a scene loaded, so the next scene's load of the
 * same file finds it mapped and relocated (dlopen only counts it once
 * more) instead of doing that work again. Each scene still checks the
 * descriptor as a render alone would (plugin.h).
 *
 * A library whose file changed on disk since it was kept (device, inode,
 * size, modification time) is let go first, so a rebuilt effect is loaded
 * anew, as the next render alone would. Not thread-safe. */
#ifndef SCN_PLUGIN_SHARE_H
#define SCN_PLUGIN_SHARE_H

#include <stdbool.h>

#include "error.h"

struct scn_plugin_share;

/* NULL when out of memory. */
struct scn_plugin_share *scn_plugin_share_new(void);
/* Drop every reference (the batch is over); NULL: nothing. */
void scn_plugin_share_free(struct scn_plugin_share *share);

/* Whether the share holds so_path as the file is now (an earlier scene
 * loaded it). A held library whose file changed is released here, so the
 * load that follows maps the new file. */
bool scn_plugin_share_holds(struct scn_plugin_share *share, const char *so_path);
/* Keep a reference to the library just loaded from so_path (not held
 * yet); -1 with err filled when it cannot. */
int scn_plugin_share_keep(struct scn_plugin_share *share, const char *so_path,
                          struct scn_error *err);

#endif /* SCN_PLUGIN_SHARE_H */
