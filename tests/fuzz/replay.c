/* replay.c - run the fuzz target over files without libFuzzer: each
 * argument is one input (the committed corpus in make check and under
 * valgrind; a reproducer by hand).  Prints how many inputs ran; a broken
 * invariant aborts inside the target. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

int main(int argc, char **argv)
{
    int i, ran = 0;
    for (i = 1; i < argc; ++i) {
        FILE *f = fopen(argv[i], "rb");
        unsigned char *buf = NULL;
        size_t n = 0, cap = 0, got;
        if (!f) {
            fprintf(stderr, "replay: cannot open %s\n", argv[i]);
            return 1;
        }
        do {
            if (n == cap) {
                unsigned char *nb = (unsigned char *)realloc(buf, cap ? 2 * cap : 4096);
                if (!nb) {
                    fprintf(stderr, "replay: out of memory\n");
                    free(buf);
                    fclose(f);
                    return 1;
                }
                buf = nb;
                cap = cap ? 2 * cap : 4096;
            }
            got = fread(buf + n, 1, cap - n, f);
            n += got;
        } while (got > 0);
        fclose(f);
        LLVMFuzzerTestOneInput(buf, n);
        free(buf);
        ++ran;
    }
    printf("replay: %d inputs, no invariant broken\n", ran);
    return 0;
}
