/* p2geom version [--json] */
#include "cli.h"
#include "cli_args.h"

int cmd_version(int argc, char **argv)
{
    int json = 0, n;
    char **operands;
    const struct cli_option opts[] = {CLI_JSON(&json)};
    const struct cli_spec spec = CLI_SPEC("version", "",
        "Print the version of the library the program runs with.", opts, 0, 0);
    int rc = cli_parse(&spec, argc, argv, &operands, &n);
    if (rc != CLI_CONTINUE)
        return rc;
    if (json) {
        printf("{\"version\": ");
        cli_json_string(p2_version());
        printf("}\n");
    } else {
        printf("p2geom %s\n", p2_version());
    }
    return CLI_OK;
}
