/* texcache_folder.c -- the texture cache's folder, its bounds and the
 * trust in it (texcache_folder.h has the rule). */
#include "texcache_folder.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "budget.h"

/* Writable by someone who is not the owner. */
static bool others_write(mode_t mode)
{
    return (mode & (S_IWGRP | S_IWOTH)) != 0;
}

bool scn_texcache_entry_trusted(const struct stat *st)
{
    return S_ISREG(st->st_mode) && st->st_uid == geteuid() && !others_write(st->st_mode);
}

/* An existing cache folder: the user's own, which nobody else may write
 * (into a shared 1777 folder anyone may plant an entry). */
static bool folder_trusted(const char *dir, const struct stat *st, char *note, size_t size)
{
    if (!S_ISDIR(st->st_mode))
        snprintf(note, size, "%s is not a folder", dir);
    else if (st->st_uid != geteuid())
        snprintf(note, size, "%s is owned by uid %u, not by this user (uid %u)", dir,
                 (unsigned)st->st_uid, (unsigned)geteuid());
    else if (others_write(st->st_mode))
        snprintf(note, size, "%s is writable by its group or others", dir);
    else
        return true;
    return false;
}

/* A folder the cache is not made yet: the nearest folder above it that
 * exists must be the user's or root's (never another user's: their HOME,
 * their ~/.cache), and not writable by others unless sticky, where
 * nobody but us may rename or remove what we make (/tmp). One that is not
 * a folder at all is passed: the mkdir will fail, and the cache is then
 * only unsaved, as before. */
static bool ancestor_allows(const char *dir, char *note, size_t size)
{
    char path[PATH_MAX];
    if (snprintf(path, sizeof path, "%s", dir) >= (int)sizeof path)
        return true; /* the mkdir will refuse the name */
    struct stat st;
    for (;;) {
        char *slash = strrchr(path, '/');
        while (slash && slash > path && slash[1] == '\0') { /* "a/b/" */
            *slash = '\0';
            slash = strrchr(path, '/');
        }
        if (!slash)
            snprintf(path, sizeof path, ".");
        else if (slash == path)
            path[1] = '\0'; /* "/" */
        else
            *slash = '\0';
        if (stat(path, &st) == 0)
            break;
        if ((errno != ENOENT && errno != ENOTDIR) || strcmp(path, "/") == 0 ||
            strcmp(path, ".") == 0)
            return true;
    }
    if (!S_ISDIR(st.st_mode))
        return true;
    if (st.st_uid != geteuid() && st.st_uid != 0) {
        snprintf(note, size, "%s would be made in %s, which is owned by uid %u, not by this user",
                 dir, path, (unsigned)st.st_uid);
        return false;
    }
    if (others_write(st.st_mode) && !(st.st_mode & S_ISVTX)) {
        snprintf(note, size, "%s would be made in %s, which others may write to", dir, path);
        return false;
    }
    return true;
}

/* The folder's path from the environment; false when turned off or there
 * is none. *home_out: HOME, for the default folder under it; else NULL. */
static bool choose_dir(char *dir, size_t size, const char **home_out)
{
    const char *set = getenv("SCENE_TEXTURE_CACHE");
    int n;
    *home_out = NULL;
    if (set && (strcmp(set, "off") == 0 || strcmp(set, "0") == 0))
        return false;
    if (set && *set) {
        n = snprintf(dir, size, "%s", set);
    } else {
        const char *xdg = getenv("XDG_CACHE_HOME"), *home = getenv("HOME");
        if (xdg && *xdg) {
            n = snprintf(dir, size, "%s/scene/textures", xdg);
        } else if (home && *home) {
            n = snprintf(dir, size, "%s/.cache/scene/textures", home);
            *home_out = home;
        } else {
            return false;
        }
    }
    return n > 0 && (size_t)n < size;
}

/* The folder's trust, as the rule says: 0 usable, -1 refused (note). */
static int check_dir(const char *dir, const char *home, char *note, size_t size)
{
    struct stat st;
    if (home) {
        if (stat(home, &st) != 0) {
            snprintf(note, size, "HOME (%s): %s", home, strerror(errno));
            return -1;
        }
        if (st.st_uid != geteuid()) {
            snprintf(note, size, "HOME (%s) is owned by uid %u, not by this user: no folder "
                     "is made in it", home, (unsigned)st.st_uid);
            return -1;
        }
    }
    if (stat(dir, &st) == 0)
        return folder_trusted(dir, &st, note, size) ? 0 : -1;
    if (errno != ENOENT)
        return 0; /* unreadable: every read misses, every write fails, no harm */
    return ancestor_allows(dir, note, size) ? 0 : -1;
}

enum scn_texcache_use scn_texcache_place(struct scn_texcache_place *place)
{
    const char *home;
    place->note[0] = '\0';
    place->max_bytes = SCN_TEXCACHE_DEFAULT_MAX;
    place->entry_max = place->max_bytes / SCN_TEXCACHE_ENTRY_SHARE;
    if (!choose_dir(place->dir, sizeof place->dir, &home))
        return SCN_TEXCACHE_USE_OFF;
    const char *max = getenv("SCENE_TEXTURE_CACHE_MAX");
    if (max && *max) {
        if (strcmp(max, "0") == 0)
            return SCN_TEXCACHE_USE_OFF;
        if (scn_parse_memory_size(max, &place->max_bytes) < 0) {
            snprintf(place->note, sizeof place->note,
                     "SCENE_TEXTURE_CACHE_MAX=%.100s: expected a size such as 512M or 2G", max);
            return SCN_TEXCACHE_USE_REFUSED;
        }
    }
    place->entry_max = place->max_bytes / SCN_TEXCACHE_ENTRY_SHARE;
    if (check_dir(place->dir, home, place->note, sizeof place->note) < 0)
        return SCN_TEXCACHE_USE_REFUSED;
    return SCN_TEXCACHE_USE_ON;
}

bool scn_texcache_make_folder(const struct scn_texcache_place *place)
{
    char path[PATH_MAX], note[sizeof place->note];
    if (snprintf(path, sizeof path, "%s", place->dir) >= (int)sizeof path)
        return false;
    for (char *p = path + 1;; p++) {
        if (*p == '/' || *p == '\0') {
            char c = *p;
            *p = '\0';
            if (mkdir(path, 0700) == 0) {
                /* mkdir's mode loses what the umask masks: 0700 exactly,
                 * so the folder is neither shut to us nor open to others. */
                if (chmod(path, 0700) != 0)
                    return false;
            } else if (errno != EEXIST) {
                return false;
            }
            *p = c;
            if (!c)
                break;
        }
    }
    /* What is there now, made by us or by someone quicker, is checked as
     * an existing folder is. */
    struct stat st;
    return stat(place->dir, &st) == 0 && folder_trusted(place->dir, &st, note, sizeof note);
}
