/* video_pipe.h -- a video file made by the ffmpeg program from raw RGB
 * frames on its standard input.
 *
 * ffmpeg writes to a hidden temporary name in the target's folder (ending
 * in the target's extension, by which ffmpeg picks the container), which is
 * renamed over the target only when ffmpeg exits 0 after the last frame;
 * on any failure, or a signal, it is removed (file_write.h), so the video
 * appears complete or not at all. */
#ifndef APP_VIDEO_PIPE_H
#define APP_VIDEO_PIPE_H

#include <stdbool.h>
#include <sys/types.h>

#include "frame_pipeline.h"

/* The containers handed to ffmpeg, as "-o" extensions. */
#define VIDEO_EXTENSIONS ".avi .gif .mkv .mov .mp4 .webm"

/* True when path ends in one of VIDEO_EXTENSIONS. */
bool video_is_container(const char *path);
/* 0 when a program named ffmpeg is on PATH; else -1 with a message. */
int video_find_ffmpeg(const char *output, struct scn_error *err);

struct video_pipe {
    struct scn_file_temp temp;
    pid_t pid;
    int fd; /* ffmpeg's standard input */
    int width, height;
};

int video_pipe_open(struct video_pipe *v, const char *path, int width, int height, double fps,
                    struct scn_error *err);
/* A frame_pipeline sink (ctx: the struct video_pipe *); frames in order. */
int video_pipe_frame(void *ctx, const struct frame *f, struct scn_error *err);
/* success: close ffmpeg's input, wait, rename on a clean exit. !success:
 * stop ffmpeg and remove what it wrote. -1 when the video was not made. */
int video_pipe_close(struct video_pipe *v, bool success, struct scn_error *err);

#endif /* APP_VIDEO_PIPE_H */
