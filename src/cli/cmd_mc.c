/* cmd_mc.c -- `skidproof mc SPEC.ini --samples N [--seed S] --out DIR
 * [-j N] [--runway-m M] [--sample K] [--progress|--quiet]`: options, the
 * spec, and the output directory's lock (the campaign's: one writer per
 * directory), then mc_run_all or mc_run_sample (mc_cli.h). */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "cli.h"
#include "mc_cli.h"
#include "out_file.h"
#include "out_guard.h"
#include "run_one.h"
#include "value_parse.h"

static int usage(const char *fmt, const char *arg)
{
    return cli_usage("mc", fmt, arg);
}

static int take_value(int argc, char **argv, int *i, const char *name, const char **value)
{
    return cli_take_value("mc", argc, argv, i, name, value);
}

static int whole(const char *name, const char *text, unsigned long max, unsigned long *out)
{
    return cli_take_whole("mc", name, text, max, out);
}

/* The numeric options; 1 consumed, 0 not one of them, -1 bad. */
static int take_number(int argc, char **argv, int *i, mc_options_t *opt)
{
    const char *v = NULL;
    unsigned long n = 0;
    int took = take_value(argc, argv, i, "--samples", &v);
    if (took != 0) {
        if (took < 0 || whole("--samples", v, MC_SAMPLES_MAX, &n) != 0) {
            return -1;
        }
        if (n == 0) {
            return -usage("--samples: %s: need at least 1", v);
        }
        opt->samples = n;
        return 1;
    }
    if ((took = take_value(argc, argv, i, "--seed", &v)) != 0) {
        if (took < 0 || whole("--seed", v, 4294967295UL, &n) != 0) {
            return -1;
        }
        opt->seed = (uint32_t)n;
        return 1;
    }
    if ((took = take_value(argc, argv, i, "--sample", &v)) != 0) {
        if (took < 0 || whole("--sample", v, MC_SAMPLES_MAX - 1, &n) != 0) {
            return -1;
        }
        opt->sample = (long)n;
        return 1;
    }
    if ((took = take_value(argc, argv, i, "--runway-m", &v)) != 0) {
        const char *why = NULL;
        if (took < 0) {
            return -1;
        }
        if (value_parse_double(v, &opt->runway_m, &why) != 0 || !(opt->runway_m > 0.0)) {
            return -usage("--runway-m: value '%s': not a length > 0 in m", v);
        }
        return 1;
    }
    return 0;
}

static int take_option(int argc, char **argv, int *i, mc_options_t *opt)
{
    int took = cli_take_out_option(argc, argv, i, &opt->out_dir);
    if (took == 0) {
        took = cli_take_jobs("mc", argc, argv, i, &opt->jobs);
    }
    if (took == 0) {
        took = take_number(argc, argv, i, opt);
    }
    if (took == 0 && strcmp(argv[*i], "--progress") == 0) {
        opt->progress = opt->progress == PROGRESS_QUIET ? PROGRESS_QUIET : PROGRESS_FORCED;
        took = 1;
    }
    if (took == 0 && strcmp(argv[*i], "--quiet") == 0) {
        opt->progress = PROGRESS_QUIET;
        took = 1;
    }
    return took;
}

static int parse_args(int argc, char **argv, mc_options_t *opt)
{
    for (int i = 1; i < argc; i++) {
        int took = take_option(argc, argv, &i, opt);
        if (took < 0) {
            return CLI_EXIT_USAGE;
        }
        if (took > 0) {
            continue;
        }
        if (argv[i][0] == '-' || opt->spec_path != NULL) {
            return usage("unexpected argument '%s'", argv[i]);
        }
        opt->spec_path = argv[i];
    }
    if (opt->spec_path == NULL) {
        return usage("%smissing SPEC.ini", "");
    }
    if (opt->out_dir == NULL) {
        return usage("%s--out DIR is required", "");
    }
    if (opt->sample < 0 && opt->samples == 0) {
        return usage("%s--samples N is required (or --sample K)", "");
    }
    if (opt->sample >= 0 && opt->samples > 0 && (size_t)opt->sample >= opt->samples) {
        char k[32];
        (void)snprintf(k, sizeof k, "%ld", opt->sample);
        return usage("--sample %s: not below --samples", k);
    }
    return CLI_EXIT_OK;
}

int cli_cmd_mc(int argc, char **argv)
{
    for (int i = 1; i < argc; i++) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            cli_print_help();
            return CLI_EXIT_OK;
        }
    }
    /* Bad arguments reach GSL only through a bug here; its default
     * handler would abort, the NaN it returns otherwise shows as null. */
    (void)gsl_set_error_handler_off();
    mc_options_t opt = {NULL, NULL, 0, 1, -1, cli_default_jobs(), NAN, PROGRESS_AUTO};
    int status = parse_args(argc, argv, &opt);
    if (status != CLI_EXIT_OK) {
        return status;
    }
    static mc_spec_t spec;
    char err[RUN_ERR_MAX];
    if (mc_spec_load(opt.spec_path, &spec, err, sizeof err) != 0) {
        (void)fprintf(stderr, "skidproof: %s\n", err);
        return CLI_EXIT_USAGE;
    }
    gsl_rng *rng = dispersion_rng_alloc();
    if (rng == NULL) {
        (void)fprintf(stderr, "skidproof: mc: out of memory for the generator\n");
        return CLI_EXIT_SIM;
    }
    int lock_fd = -1;
    status = cli_open_out(opt.out_dir, &lock_fd);
    if (status == CLI_EXIT_OK) {
        status = opt.sample >= 0 ? mc_run_sample(&spec, &opt, rng) : mc_run_all(&spec, &opt, rng);
    }
    out_dir_unlock(lock_fd);
    gsl_rng_free(rng);
    return status;
}
