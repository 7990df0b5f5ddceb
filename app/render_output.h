/* render_output.h -- what `scene render -o` names: an image (its format
 * from the extension), a frame pattern, standard output, a video through
 * ffmpeg, or a folder for a batch of scenes; and the batch naming rule. */
#ifndef APP_RENDER_OUTPUT_H
#define APP_RENDER_OUTPUT_H

#include <stdbool.h>
#include <stddef.h>

#include "libscene.h"

enum render_output_kind {
    OUTPUT_IMAGE,  /* a file (with --frames, a pattern of files) */
    OUTPUT_STDOUT, /* "-": PNG, or raw RGB with --raw */
    OUTPUT_VIDEO,  /* .mp4, .mkv ... through ffmpeg */
    OUTPUT_FOLDER, /* "DIR/" (the slash says so): DIR/<scene name>.<ext> */
};

struct render_output {
    enum render_output_kind kind;
    bool is_float; /* the image format holds float pixels (EXR, HDR) */
};

/* Classify `output` (for a folder, images of extension `folder_ext`, e.g.
 * ".png"). An image extension nothing can write is refused with the list of
 * what can be. */
int render_output_classify(const char *output, const char *folder_ext,
                           struct render_output *out, struct scn_error *err);

/* The batch naming rule: DIR/<scene file name without its extension><ext>
 * (scenes/pool.json into out/ as .png: out/pool.png). -1 when too long. */
int render_output_batch_name(const char *dir, const char *scene_path, const char *ext,
                             char *path, size_t size);

#endif /* APP_RENDER_OUTPUT_H */
