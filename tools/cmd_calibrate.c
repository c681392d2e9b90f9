/* p2geom calibrate [--skew] [--principal-point cx,cy] [--closed-form] [--json] FILE... */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_args.h"
#include "readpts.h"

#define TOL P2_TOL_DEFAULT
#define CALIB_TOL 1e-10

int cmd_calibrate(int argc, char **argv)
{
    const char *pp_arg = NULL;
    int skew = 0, closed = 0, json = 0, m;
    char **files;
    const struct cli_option opts[] = {
        CLI_FLAG("--skew", &skew, "estimate the skew too (default 0; needs 3 views)"),
        CLI_STRING("--principal-point", &pp_arg, "cx,cy", "a known principal point"),
        CLI_FLAG("--closed-form", &closed, "K from the homographies alone, no refinement"),
        CLI_JSON(&json),
    };
    const struct cli_spec spec = CLI_SPEC("calibrate", "FILE...",
        "Calibrate a camera without lens distortion from views of a plane: each\n"
        "FILE holds one view's matches 'X Y x y' (a point of the plane, its\n"
        "pixel), the same plane points in the same order in every file.  Print\n"
        "K, the RMS reprojection error and each view's pose of the plane.",
        opts, 1, 1 << 20);
    int status = cli_parse(&spec, argc, argv, &files, &m);
    if (status != CLI_CONTINUE)
        return status;
    p2_calib_options opt = {sizeof opt, skew ? P2_CALIB_SKEW : 0u, {0, 0}, 0, 0, 0, 0};
    if (pp_arg) {
        char *args[1] = {(char *)pp_arg};
        if (cli_read_numbers(opt.principal_point, 2, 1, args, "calibrate") != CLI_OK)
            return cli_usage_error("calibrate", "--principal-point '%s': give cx,cy", pp_arg);
        opt.flags |= P2_CALIB_FIX_PRINCIPAL_POINT;
    }
    size_t k = (size_t)m, n = 0;
    p2_mat3 *hs = malloc(k * sizeof *hs), *rots = malloc(k * sizeof *rots);
    p2_vec3 *ts = malloc(k * sizeof *ts);
    double *plane = NULL, *img = NULL;
    int rc = P2_OK;
    if (!hs || !rots || !ts) {
        status = cli_fail("calibrate", P2_ENOMEM);
        goto done;
    }
    for (size_t j = 0; j < k; j++) {
        double *rows = NULL;
        size_t nj = 0;
        if ((status = read_rows_file(&rows, &nj, files[j], 4, "calibrate", NULL)) != CLI_OK)
            goto done;
        if (j == 0) {
            n = nj;
            plane = malloc((2 * n + 1) * sizeof *plane);
            img = malloc((2 * n * k + 1) * sizeof *img);
            if (!plane || !img) {
                free(rows);
                status = cli_fail("calibrate", P2_ENOMEM);
                goto done;
            }
            for (size_t i = 0; i < n; i++)
                memcpy(plane + 2 * i, rows + 4 * i, 2 * sizeof *plane);
        }
        int same = nj == n;
        for (size_t i = 0; same && i < n; i++)
            same = rows[4 * i] == plane[2 * i] && rows[4 * i + 1] == plane[2 * i + 1];
        if (!same || n < 4) {
            fprintf(stderr, "p2geom calibrate: %s: %s\n", files[j],
                    n < 4 ? "at least 4 points are needed"
                          : "not the plane points of the first file, in its order");
            free(rows);
            status = CLI_USAGE;
            goto done;
        }
        for (size_t i = 0; i < n; i++)
            memcpy(img + 2 * (n * j + i), rows + 4 * i + 2, 2 * sizeof *img);
        free(rows);
        /* noise in the image only: the transfer error is the ML cost */
        rc = p2_homography_estimate(&hs[j], NULL, NULL, n, plane, img + 2 * n * j,
                                    P2_COST_TRANSFER, NULL, TOL, NULL, 0);
        if (rc != P2_OK) {
            fprintf(stderr, "p2geom calibrate: %s: no homography: %s\n", files[j],
                    p2_strerror(rc));
            status = CLI_FAIL;
            goto done;
        }
    }
    p2_calib_info info = {sizeof info, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0};
    p2_mat3 kk;
    rc = p2_calibrate_from_homographies(&kk, rots, ts, &info, k, hs, closed ? 0 : n, plane, img,
                                        &opt, CALIB_TOL);
    if (rc == P2_EDEGENERATE) {
        fprintf(stderr, "p2geom calibrate: the views do not determine K (parallel planes, a "
                        "camera turned about its axis, too few distinct views)\n");
        status = CLI_FAIL;
        goto done;
    }
    if (rc == P2_ERANGE) {
        fprintf(stderr, "p2geom calibrate: the residuals call for a lens-distortion model, "
                        "which p2geom does not have\n");
        status = CLI_FAIL;
        goto done;
    }
    if (rc != P2_OK) {
        status = cli_fail("calibrate", rc);
        goto done;
    }
    if (json) {
        printf("{\"K\": ");
        cli_json_mat3(&kk);
        printf(", \"views\": %zu, \"points\": %zu, \"rms\": ", k, n);
        cli_json_number(info.final_rms);
        printf(", \"distortion_z\": ");
        cli_json_number(info.distortion_z);
        printf(", \"poses\": [");
        for (size_t j = 0; j < k; j++) {
            printf("%s{\"R\": ", j ? ", " : "");
            cli_json_mat3(&rots[j]);
            printf(", \"t\": ");
            cli_json_vec(ts[j].v, 3);
            printf("}");
        }
        printf("]}\n");
    } else {
        printf("K: %.10g %.10g %.10g; 0 %.10g %.10g; 0 0 1\n", kk.m[0][0], kk.m[0][1] + 0.0,
               kk.m[0][2], kk.m[1][1], kk.m[1][2]);
        printf("views: %zu\npoints: %zu\nrms: %.6g\n", k, n, info.final_rms);
        for (size_t j = 0; j < k; j++)
            printf("view %zu: t %.10g %.10g %.10g\n", j + 1, ts[j].v[0], ts[j].v[1], ts[j].v[2]);
    }
    status = CLI_OK;
done:
    free(hs);
    free(rots);
    free(ts);
    free(plane);
    free(img);
    return status;
}
