/* view_live.h -- what `scene view` keeps up to date while it runs: the
 * scene file and the effects' GLSL reloaded when saved, and the window's
 * title (the scene, the frame time, the last error). */
#ifndef APP_VIEW_LIVE_H
#define APP_VIEW_LIVE_H

#include <stdbool.h>

#include "file_watch.h"
#include "libscene.h"

struct app_view_live {
    struct app_file_watch scene_file;
    double last_check, last_title, last_frame;
    double frame_ms;                /* smoothed; 0 before the second frame */
    char error[SCN_ERROR_SIZE];     /* the last reload's error; "" once one succeeds */
};

/* scene_path: the name the scene was opened by, which outlives every
 * reload (the scene's own copy does not). */
void app_view_live_init(struct app_view_live *l, const char *scene_path, double now);

/* At most four times a second: read the scene file again when its content
 * changed (o: the options it was opened with), and rebuild the programs
 * whose GLSL changed. True when s now holds a new scene; a refused one is
 * printed once, kept in the title, and the old scene draws on. */
bool app_view_live_reload(struct app_view_live *l, struct scn_session *s,
                          const struct scn_session_options *o, double now);

/* Once a frame: the frame time, and the title twice a second. */
void app_view_live_frame(struct app_view_live *l, const struct scn_session *s, double now);

#endif /* APP_VIEW_LIVE_H */
