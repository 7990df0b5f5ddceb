/* frame_sinks.h -- where a read-back frame goes (a frame_pipeline sink):
 * an image file written atomically, or standard output as PNG or as raw
 * RGB bytes (8 bits a channel, rows top first, frames one after another:
 * ffmpeg's rawvideo rgb24). */
#ifndef APP_FRAME_SINKS_H
#define APP_FRAME_SINKS_H

#include <stdbool.h>
#include <stdint.h>

#include "frame_pipeline.h"

/* An image file, in two steps: frame_prepare_file encodes f (ctx: a
 * const struct scn_encode_options *) into f->encoded, frame_sink_file
 * writes that to f->path atomically (file_write.h). */
int frame_prepare_file(void *ctx, struct frame *f, struct scn_error *err);
int frame_sink_file(void *ctx, const struct frame *f, struct scn_error *err);

struct stream_sink {
    int fd;
    bool raw; /* raw RGB; else PNG */
    struct scn_encode_options encode;
};
/* ctx: a struct stream_sink *. Frames must come in order (one worker). */
int frame_sink_stream(void *ctx, const struct frame *f, struct scn_error *err);

/* Every byte written to fd, retrying on EINTR; -1 with errno. */
int write_fully(int fd, const void *bytes, size_t size);

#endif /* APP_FRAME_SINKS_H */
