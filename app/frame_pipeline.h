/* frame_pipeline.h -- read-back frames handed from the render thread to
 * worker threads that encode and write them, through a bounded queue.
 *
 * The render thread draws and reads back (GL lives on that thread alone);
 * workers take frames in the order they were handed over. Each frame goes
 * through two steps: `prepare` (optional: the encoding, the costly part),
 * run by several workers at once, then `sink` (writing it out), run for
 * one frame at a time and always in the order the frames were handed
 * over, whatever the number of workers. So a stream sees its frames in
 * order, and the files of a sequence appear in frame order: when a run is
 * stopped (a failure, a signal), the frames written are a run with no gap
 * from the first, and a farm or a script can resume from the first frame
 * missing.
 *
 * The first failure stops the run: frames not yet started are dropped,
 * frames prepared but not yet written are dropped, the one being written
 * finishes (or its sink removes what it wrote), and push/finish report
 * that first failure. */
#ifndef APP_FRAME_PIPELINE_H
#define APP_FRAME_PIPELINE_H

#include <stdbool.h>

#include "libscene.h"

struct frame {
    long number;         /* the frame number (--frames A:B) */
    double started;      /* monotonic seconds when its draw began */
    struct scn_image image;
    char path[4096];     /* where it goes (or a label for a stream) */
    /* Filled by a prepare step for its sink (malloc'd; freed with the
     * frame): the encoded file. */
    void *encoded;
    size_t encoded_size;
    long sequence;       /* the pipeline's: the order it was handed over */
};

/* Prepares one frame for its sink (e.g. encodes it into f->encoded); must
 * be safe to call from several workers at once. */
typedef int (*frame_prepare_fn)(void *ctx, struct frame *f, struct scn_error *err);
/* Writes one frame: called one frame at a time, in the order handed over. */
typedef int (*frame_sink_fn)(void *ctx, const struct frame *f, struct scn_error *err);
/* Called once per frame written, one call at a time (progress). */
typedef void (*frame_done_fn)(void *ctx, const struct frame *f);

struct frame_pipeline_options {
    int workers;     /* 1..FRAME_PIPELINE_MAX_WORKERS */
    int queue_depth; /* frames waiting, 1..; read-back memory is bounded by it */
    frame_prepare_fn prepare; /* may be NULL; given sink_ctx */
    frame_sink_fn sink;
    void *sink_ctx;
    frame_done_fn done; /* may be NULL */
    void *done_ctx;
};
#define FRAME_PIPELINE_MAX_WORKERS 16

struct frame_pipeline;

int frame_pipeline_start(struct frame_pipeline **out, const struct frame_pipeline_options *o,
                         struct scn_error *err);
/* Hand f over (malloc'd; the pipeline frees it and its image from now on,
 * also on failure). Blocks while the queue is full. -1 once any frame has
 * failed, with that failure in err. */
int frame_pipeline_push(struct frame_pipeline *p, struct frame *f, struct scn_error *err);
/* True once a frame has failed (finish will report it). */
bool frame_pipeline_failed(struct frame_pipeline *p);
/* Wait for every frame handed over, end the workers, free p; -1 with the
 * first failure. */
int frame_pipeline_finish(struct frame_pipeline *p, struct scn_error *err);

/* Monotonic seconds, for frame times. */
double frame_clock(void);

#endif /* APP_FRAME_PIPELINE_H */
