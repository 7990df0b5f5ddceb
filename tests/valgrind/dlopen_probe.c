/* dlopen_probe.c -- loads each shared object named on the command line, in
 * order, the way the core loads a module (dlopen, RTLD_NOW | RTLD_LOCAL),
 * and exits 0 when every one loaded. tools/valgrind-unit.sh runs it under
 * valgrind before the runners to learn whether valgrind can execute the
 * start-up code (static initialisers) of a module's libraries on this host:
 * a library that executes an instruction valgrind does not emulate here
 * (libhwy's RDTSCP on a CPU that does not advertise it, say) makes
 * valgrind raise SIGILL inside dlopen, and the probe's log says which
 * library and which bytes. Nothing of the core is linked: the probe tells
 * about the libraries, not about our code. */
#include <dlfcn.h>
#include <stdio.h>

int main(int argc, char **argv)
{
    if (argc < 2) {
        fprintf(stderr, "usage: dlopen_probe LIBRARY...\n");
        return 2;
    }
    for (int i = 1; i < argc; i++) {
        if (!dlopen(argv[i], RTLD_NOW | RTLD_LOCAL)) {
            const char *why = dlerror();
            fprintf(stderr, "dlopen_probe: %s\n", why ? why : argv[i]);
            return 1;
        }
    }
    return 0;
}
