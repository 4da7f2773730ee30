/* search_json.c -- see search_json.h. */
#include "search_json.h"

#include "json_writer.h"

#define SEARCH_SEED_DERIVATION                                                               \
    "start k: nlopt_srand(fmix32((seed * 0x9E3779B9 + k) mod 2^32)), fmix32 = MurmurHash3's " \
    "32-bit finaliser (the derivation of mc's samples)"

static void write_box(json_writer_t *w, const search_spec_t *spec)
{
    json_key_object_begin(w, "box");
    for (size_t i = 0; i < spec->box.disp.count; i++) {
        const dispersion_entry_t *e = &spec->box.disp.e[i];
        char name[2 * INI_LOADER_NAME_MAX];
        dispersion_name(e, name, sizeof name);
        json_key_object_begin(w, name);
        json_key_double(w, "lo", e->lo);
        json_key_double(w, "hi", e->hi);
        json_object_end(w);
    }
    json_object_end(w);
}

static void write_worst(json_writer_t *w, const search_spec_t *spec, const search_result_t *r)
{
    const search_eval_t *e = r->worst_eval;
    json_key_object_begin(w, "worst");
    json_key_int(w, "eval", (long)r->worst);
    json_key_int(w, "start", (long)e->start);
    json_key_string(w, "phase", e->phase == SEARCH_PHASE_LOCAL ? "local" : "global");
    json_key_string(w, "status", mc_sample_status_text(e->status));
    json_key_double(w, "objective", e->objective);
    json_key_object_begin(w, "values");
    for (size_t i = 0; i < spec->box.disp.count; i++) {
        char name[2 * INI_LOADER_NAME_MAX];
        dispersion_name(&spec->box.disp.e[i], name, sizeof name);
        json_key_double(w, name, e->x[i]);
    }
    json_object_end(w);
    json_key_bool(w, "stopped", e->stopped);
    json_key_double(w, "stop_distance_m", e->stop_distance_m);
    json_key_double(w, "locked_wheel_time_s", e->locked_wheel_time_s);
    json_key_double(w, "touchdown_time_s", e->touchdown_time_s);
    if (r->scenario != NULL) { /* absent: no evaluation was simulated, no worst.ini */
        json_key_string(w, "scenario", r->scenario);
    }
    json_object_end(w);
}

static void write_starts(json_writer_t *w, const search_result_t *r)
{
    json_key_object_begin(w, "starts_run");
    for (size_t k = 0; k < r->start_count; k++) {
        const search_start_info_t *s = &r->starts[k];
        char key[32];
        (void)snprintf(key, sizeof key, "%zu", k);
        json_key_object_begin(w, key);
        json_key_int(w, "nlopt_seed", (long)s->seed);
        json_key_int(w, "evaluations", (long)s->evals);
        json_key_int(w, "first_eval", (long)s->first);
        json_key_int(w, "worst_eval", (long)s->best);
        json_key_string(w, "global_result", s->global_result);
        json_key_int(w, "global_code", s->global_code);
        json_key_string(w, "local_result", s->local_result);
        json_key_int(w, "local_code", s->local_code);
        json_object_end(w);
    }
    json_object_end(w);
}

int search_json_write(FILE *fp, const search_spec_t *spec, const search_result_t *r)
{
    json_writer_t w;
    json_begin(&w, fp);
    json_key_string(&w, "spec", spec->box.path);
    json_key_string(&w, "objective", search_objective_name(spec->objective));
    json_key_string(&w, "worst_is", search_objective_maximised(spec->objective) ? "largest"
                                                                                : "smallest");
    json_key_double(&w, "runway_m", spec->runway_m);
    json_key_double(&w, "not_stopped_penalty_m", SEARCH_NOT_STOPPED_PENALTY_M);
    json_key_double(&w, "failed_cost", SEARCH_FAILED_COST);
    json_key_string(&w, "algorithm", spec->algorithm);
    json_key_string(&w, "local_algorithm", spec->local_algorithm);
    json_key_double(&w, "local_fraction", spec->local_fraction);
    json_key_int(&w, "max_evals", (long)spec->max_evals);
    json_key_int(&w, "starts", (long)spec->starts);
    json_key_int(&w, "seed", (long)r->seed);
    json_key_string(&w, "seed_derivation", SEARCH_SEED_DERIVATION);
    write_box(&w, spec);
    json_key_int(&w, "evaluations", (long)r->evals);
    json_key_int(&w, "evaluations_failed", (long)r->failed);
    write_worst(&w, spec, r);
    const search_start_info_t *best = &r->starts[r->worst_eval->start];
    json_key_string(&w, "nlopt_result", r->worst_eval->phase == SEARCH_PHASE_LOCAL
                                             ? best->local_result
                                             : best->global_result);
    write_starts(&w, r);
    json_end(&w);
    return json_ok(&w) ? 0 : -1;
}
