/* render_output.c -- classifying `-o` and naming a batch's images
 * (render_output.h). */
#include "render_output.h"

#include <stdio.h>
#include <string.h>
#include <sys/stat.h>

#include "video_pipe.h"

/* Only a trailing slash names a folder: an existing folder named without
 * one stays the error it was ("is a folder"), not a batch into it. */
static bool is_folder(const char *output)
{
    size_t n = strlen(output);
    return n > 0 && output[n - 1] == '/';
}

/* A video extension (.gif) names ffmpeg's container, not the image writer:
 * the list of images leaves it out. */
static void drop_video_extensions(char *list)
{
    char kept[2048] = "";
    size_t used = 0;
    for (char *ext = strtok(list, " "); ext; ext = strtok(NULL, " ")) {
        if (video_is_container(ext))
            continue;
        int n = snprintf(kept + used, sizeof kept - used, "%s%s", used ? " " : "", ext);
        if (n < 0 || (size_t)n >= sizeof kept - used)
            break;
        used += (size_t)n;
    }
    memcpy(list, kept, used + 1);
}

int render_output_classify(const char *output, const char *folder_ext,
                           struct render_output *out, struct scn_error *err)
{
    memset(out, 0, sizeof *out);
    const char *probe = output;
    char name[64];
    if (strcmp(output, "-") == 0) {
        out->kind = OUTPUT_STDOUT;
        return 0;
    }
    if (is_folder(output)) {
        out->kind = OUTPUT_FOLDER;
        snprintf(name, sizeof name, "x%s", folder_ext);
        probe = name;
    } else if (video_is_container(output)) {
        out->kind = OUTPUT_VIDEO;
        return 0;
    } else {
        out->kind = OUTPUT_IMAGE;
        /* An existing folder named without its '/' and with no extension:
         * the one hint, not the list of formats an extension could have
         * been (a folder named like an image, "a.png", keeps the file
         * check's "is a folder"). */
        const char *last = strrchr(output, '/');
        struct stat st;
        if (!strchr(last ? last + 1 : output, '.') && stat(output, &st) == 0 &&
            S_ISDIR(st.st_mode))
            return scn_fail(err, "-o %s: is a folder: write -o %s/ to render into it", output,
                            output);
    }
    /* PNG and EXR are answered here, without loading OpenImageIO before
     * the scene's assets (-v tells whether they needed it; generated
     * textures do not). */
    const char *slash = strrchr(probe, '/');
    const char *base = slash ? slash + 1 : probe;
    const char *dot = strrchr(base, '.');
    if (dot && dot != base && (strcmp(dot, ".png") == 0 || strcmp(dot, ".exr") == 0)) {
        out->is_float = strcmp(dot, ".exr") == 0;
        return 0;
    }
    struct scn_error why;
    if (scn_image_format_info(probe, &out->is_float, &why) == 0)
        return 0;
    char list[2048] = "";
    struct scn_error ignored;
    if (scn_image_writable_extensions(list, sizeof list, &ignored) != 0)
        snprintf(list, sizeof list, "(the image module did not say)");
    drop_video_extensions(list);
    return scn_fail(err, "-o %s: %s; supported: images %s; videos through ffmpeg "
                    VIDEO_EXTENSIONS "; - for standard output", output, why.message, list);
}

int render_output_batch_name(const char *dir, const char *scene_path, const char *ext,
                             char *path, size_t size)
{
    const char *slash = strrchr(scene_path, '/');
    const char *base = slash ? slash + 1 : scene_path;
    const char *dot = strrchr(base, '.');
    int stem = dot && dot != base ? (int)(dot - base) : (int)strlen(base);
    size_t n = strlen(dir);
    const char *sep = n > 0 && dir[n - 1] == '/' ? "" : "/";
    int written = snprintf(path, size, "%s%s%.*s%s", dir, sep, stem, base, ext);
    return written < 0 || (size_t)written >= size ? -1 : 0;
}
