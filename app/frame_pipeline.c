/* frame_pipeline.c -- the bounded queue of read-back frames and the workers
 * that drain it (frame_pipeline.h). */
#include "frame_pipeline.h"

#include <pthread.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

struct frame_pipeline {
    struct frame_pipeline_options o;
    pthread_mutex_t lock;
    pthread_cond_t not_empty, not_full;
    pthread_cond_t turn;   /* next_to_write moved on */
    struct frame **ring; /* queue_depth slots */
    int head, count;
    long handed_over;      /* frames pushed: the next one's sequence */
    long next_to_write;    /* the sequence whose sink runs next */
    bool closing; /* no more frames will come */
    bool failed;
    struct scn_error first_error;
    pthread_t threads[FRAME_PIPELINE_MAX_WORKERS];
    int started;
};

double frame_clock(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + (double)ts.tv_nsec * 1e-9;
}

static void free_frame(struct frame *f)
{
    scn_image_free(&f->image);
    free(f->encoded);
    free(f);
}

/* Record a failure (the first one wins) and wake everyone waiting: the
 * producer for room, the workers for their turn. Under the lock. */
static void fail_locked(struct frame_pipeline *p, const struct scn_error *err)
{
    if (p->failed)
        return;
    p->failed = true;
    p->first_error = *err;
    pthread_cond_broadcast(&p->not_full);
    pthread_cond_broadcast(&p->turn);
}

static void *worker(void *arg)
{
    struct frame_pipeline *p = arg;
    pthread_mutex_lock(&p->lock);
    for (;;) {
        while (p->count == 0 && !p->closing)
            pthread_cond_wait(&p->not_empty, &p->lock);
        if (p->count == 0)
            break;
        struct frame *f = p->ring[p->head];
        p->head = (p->head + 1) % p->o.queue_depth;
        p->count--;
        pthread_cond_signal(&p->not_full);
        /* After a failure the rest is dropped, not written. */
        if (p->failed) {
            free_frame(f);
            continue;
        }
        pthread_mutex_unlock(&p->lock);
        struct scn_error err;
        int rc = p->o.prepare ? p->o.prepare(p->o.sink_ctx, f, &err) : 0;
        pthread_mutex_lock(&p->lock);
        if (rc != 0) {
            fail_locked(p, &err);
        } else {
            /* Written in the order handed over: wait for the frames before
             * this one, unless the run has failed (then it is dropped). */
            while (p->next_to_write != f->sequence && !p->failed)
                pthread_cond_wait(&p->turn, &p->lock);
            if (!p->failed) {
                pthread_mutex_unlock(&p->lock);
                rc = p->o.sink(p->o.sink_ctx, f, &err);
                pthread_mutex_lock(&p->lock);
                if (rc != 0)
                    fail_locked(p, &err);
                else if (p->o.done)
                    p->o.done(p->o.done_ctx, f);
                p->next_to_write++;
                pthread_cond_broadcast(&p->turn);
            }
        }
        free_frame(f);
    }
    pthread_mutex_unlock(&p->lock);
    return NULL;
}

static void stop_workers(struct frame_pipeline *p)
{
    pthread_mutex_lock(&p->lock);
    p->closing = true;
    pthread_cond_broadcast(&p->not_empty);
    pthread_mutex_unlock(&p->lock);
    for (int i = 0; i < p->started; i++)
        pthread_join(p->threads[i], NULL);
}

static void destroy(struct frame_pipeline *p)
{
    pthread_mutex_destroy(&p->lock);
    pthread_cond_destroy(&p->not_empty);
    pthread_cond_destroy(&p->not_full);
    pthread_cond_destroy(&p->turn);
    free(p->ring);
    free(p);
}

int frame_pipeline_start(struct frame_pipeline **out, const struct frame_pipeline_options *o,
                         struct scn_error *err)
{
    if (o->workers < 1 || o->workers > FRAME_PIPELINE_MAX_WORKERS || o->queue_depth < 1 ||
        !o->sink)
        return scn_fail(err, "frame pipeline: %d workers and a queue of %d frames", o->workers,
                        o->queue_depth);
    struct frame_pipeline *p = calloc(1, sizeof *p);
    if (!p)
        return scn_fail(err, "out of memory starting the encoders");
    p->ring = calloc((size_t)o->queue_depth, sizeof *p->ring);
    if (!p->ring) {
        free(p);
        return scn_fail(err, "out of memory starting the encoders");
    }
    p->o = *o;
    pthread_mutex_init(&p->lock, NULL);
    pthread_cond_init(&p->not_empty, NULL);
    pthread_cond_init(&p->not_full, NULL);
    pthread_cond_init(&p->turn, NULL);
    for (; p->started < o->workers; p->started++)
        if (pthread_create(&p->threads[p->started], NULL, worker, p) != 0)
            break;
    if (p->started == 0) {
        destroy(p);
        return scn_fail(err, "cannot start an encoder thread");
    }
    /* Fewer workers than asked for still write every frame. */
    *out = p;
    return 0;
}

int frame_pipeline_push(struct frame_pipeline *p, struct frame *f, struct scn_error *err)
{
    pthread_mutex_lock(&p->lock);
    while (p->count == p->o.queue_depth && !p->failed)
        pthread_cond_wait(&p->not_full, &p->lock);
    if (p->failed) {
        *err = p->first_error;
        pthread_mutex_unlock(&p->lock);
        free_frame(f);
        return -1;
    }
    f->sequence = p->handed_over++;
    p->ring[(p->head + p->count) % p->o.queue_depth] = f;
    p->count++;
    pthread_cond_signal(&p->not_empty);
    pthread_mutex_unlock(&p->lock);
    return 0;
}

bool frame_pipeline_failed(struct frame_pipeline *p)
{
    pthread_mutex_lock(&p->lock);
    bool failed = p->failed;
    pthread_mutex_unlock(&p->lock);
    return failed;
}

int frame_pipeline_finish(struct frame_pipeline *p, struct scn_error *err)
{
    stop_workers(p);
    int rc = 0;
    if (p->failed) {
        *err = p->first_error;
        rc = -1;
    }
    destroy(p);
    return rc;
}
