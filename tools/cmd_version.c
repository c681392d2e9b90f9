/* p2geom version */
#include "cli.h"

int cmd_version(int argc, char **argv)
{
    (void)argv;
    if (argc != 1) {
        fprintf(stderr, "usage: p2geom version\n");
        return CLI_USAGE;
    }
    printf("p2geom %s\n", p2_version());
    return CLI_OK;
}
