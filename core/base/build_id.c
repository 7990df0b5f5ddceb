/* build_id.c -- the GNU build-id of the object holding a function (see
 * build_id.h): dladdr names the object, dl_iterate_phdr walks its program
 * headers to the PT_NOTE segment with the NT_GNU_BUILD_ID note; the
 * object's link map gives its file name for scn_object_dir. */
#define _GNU_SOURCE /* dladdr, dladdr1, dl_iterate_phdr */
#include "build_id.h"

#include <dlfcn.h>
#include <elf.h>
#include <limits.h>
#include <link.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct search {
    uintptr_t code;                    /* the address to find */
    unsigned char id[SCN_BUILD_ID_MAX];
    size_t size;                       /* 0: not found */
    int found_object;
};

/* Notes are 4-byte aligned in the ELF files GNU ld and gold write. */
static size_t align4(size_t n)
{
    return (n + 3) & ~(size_t)3;
}

/* The build-id in one PT_NOTE segment of size bytes at notes. */
static size_t note_build_id(const unsigned char *notes, size_t size,
                            unsigned char id[SCN_BUILD_ID_MAX])
{
    size_t at = 0;
    while (at + sizeof(ElfW(Nhdr)) <= size) {
        ElfW(Nhdr) nh;
        memcpy(&nh, notes + at, sizeof nh);
        size_t name_at = at + sizeof nh, desc_at = name_at + align4(nh.n_namesz);
        if (desc_at > size || nh.n_descsz > size - desc_at)
            return 0;
        if (nh.n_type == NT_GNU_BUILD_ID && nh.n_namesz == 4 &&
            memcmp(notes + name_at, "GNU", 4) == 0) {
            if (nh.n_descsz == 0 || nh.n_descsz > SCN_BUILD_ID_MAX)
                return 0;
            memcpy(id, notes + desc_at, nh.n_descsz);
            return nh.n_descsz;
        }
        at = desc_at + align4(nh.n_descsz);
    }
    return 0;
}

/* dl_iterate_phdr's callback: the object one of whose loaded segments
 * holds the address (so a PIE, whose load bias is not its base, is found
 * as surely as a shared object), then its build-id. */
static int visit(struct dl_phdr_info *info, size_t size, void *data)
{
    (void)size;
    struct search *s = data;
    int holds = 0;
    for (int i = 0; i < info->dlpi_phnum && !holds; i++) {
        const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
        uintptr_t start = (uintptr_t)info->dlpi_addr + ph->p_vaddr;
        holds = ph->p_type == PT_LOAD && s->code >= start && s->code - start < ph->p_memsz;
    }
    if (!holds)
        return 0;
    s->found_object = 1;
    for (int i = 0; i < info->dlpi_phnum && s->size == 0; i++) {
        const ElfW(Phdr) *ph = &info->dlpi_phdr[i];
        if (ph->p_type == PT_NOTE)
            s->size = note_build_id((const unsigned char *)(info->dlpi_addr + ph->p_vaddr),
                                    ph->p_filesz, s->id);
    }
    return 1; /* stop: this is the object */
}

size_t scn_build_id_of(const void *code, unsigned char id[SCN_BUILD_ID_MAX])
{
    /* dladdr tells whether the address belongs to any loaded object at
     * all; an address outside every object (a JIT's, say) has no build. */
    Dl_info where;
    if (!code || dladdr(code, &where) == 0 || !where.dli_fbase)
        return 0;
    struct search s;
    memset(&s, 0, sizeof s);
    s.code = (uintptr_t)code;
    dl_iterate_phdr(visit, &s);
    if (!s.found_object || s.size == 0)
        return 0;
    memcpy(id, s.id, s.size);
    return s.size;
}

int scn_object_dir(const void *code, char *dir, size_t size)
{
    /* The link map, not dli_fname: for the executable glibc gives argv[0]
     * there, which may be relative to a folder since left or a bare name
     * found on PATH; the executable's map has the empty name instead. */
    Dl_info where;
    struct link_map *map = NULL;
    if (!code || dladdr1(code, &where, (void **)&map, RTLD_DL_LINKMAP) == 0 || !map ||
        !map->l_name || !map->l_name[0])
        return -1;
    char resolved[PATH_MAX];
    if (!realpath(map->l_name, resolved))
        return -1;
    char *slash = strrchr(resolved, '/');
    if (!slash)
        return -1;
    *slash = '\0';
    int n = snprintf(dir, size, "%s", slash == resolved ? "/" : resolved);
    return n < 0 || (size_t)n >= size ? -1 : 0;
}
