/* foreign_init.c -- a shared object whose initialiser executes an
 * instruction valgrind's x86-64 front end (VEX, 3.19) does not decode:
 * an EVEX-encoded AVX-512 instruction, vpxord zmm0, zmm0, zmm0
 * (62 F1 7D 48 EF C0; Intel SDM vol. 2, VPXORD). Valgrind has no AVX-512
 * support, whatever the host CPU offers, so under valgrind this library's
 * start-up always raises SIGILL, as libhwy's RDTSCP does on a CPU without
 * the rdtscp flag. tests/cli/valgrind_foreign.sh hands it to
 * tools/valgrind-unit.sh's probe (VALGRIND_UNIT_PROBE_PRELOAD) to force the
 * foreign-instruction path on any host: copied outside the tree it must be
 * reported as a foreign library and the run must pass; inside the build
 * tree it must fail the run as an instruction in our own code.
 * Never loaded outside valgrind (natively the instruction needs AVX-512). */

void scn_foreign_init_marker(void);
void scn_foreign_init_marker(void) {}

#if defined(__x86_64__)
__attribute__((constructor)) static void run_an_instruction_valgrind_rejects(void)
{
    __asm__ volatile(".byte 0x62, 0xf1, 0x7d, 0x48, 0xef, 0xc0" ::: "xmm0");
}
#endif /* elsewhere the library is empty and the test skips (uname -m) */
