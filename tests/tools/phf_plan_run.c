/* phf_plan_run.c -- test tool: plans a paper scenario in C (no JSON, no
 * Python) with a few settings changed, and prints the outcome, so that the
 * Python bindings' plan() can be compared with a run of the core itself.
 *
 *     phf_plan_run POSE SEED UNIFORM_START [OPTIMIZER]
 *
 * POSE 1 .. 4 (examples/scenarios/paper-poseN.json, compiled in by
 * tools/scenario2c.py), SEED the planner seed, UNIFORM_START 0 or 1
 * (phf_plan_settings.uniform_start), OPTIMIZER a registry name (default:
 * the scenario's, mhpsga).  Output (numbers %.17g):
 *     status NAME
 *     feasible F
 *     fitness X
 *     evaluations N
 *     length X
 * Exit status 0 when the plan ran, 2 on bad arguments, 1 when it failed. */
#include <stdio.h>
#include <stdlib.h>
#include "paper_scenarios.h"

static phf_plan_workspace ws;
static phf_plan_result res;

int main(int argc, char **argv)
{
    phf_scenario sc;
    phf_plan_settings set;
    phf_opt_registry reg;
    const phf_optimizer *opt = NULL;
    phf_status st;
    int pose;
    if (argc < 4 || argc > 5 || (pose = atoi(argv[1])) < 1 || pose > PAPER_POSE_COUNT) {
        fprintf(stderr, "usage: phf_plan_run POSE(1..%d) SEED UNIFORM_START [OPTIMIZER]\n", PAPER_POSE_COUNT);
        return 2;
    }
    paper_pose_fill[pose - 1](&sc, &set);
    set.seed = strtoull(argv[2], NULL, 10);
    set.uniform_start = atoi(argv[3]);
    if (argc == 5) {
        if (phf_opt_registry_init(&reg) != PHF_OK || phf_opt_registry_find(&reg, argv[4], &opt) != PHF_OK) {
            fprintf(stderr, "phf_plan_run: unknown optimiser %s\n", argv[4]);
            return 2;
        }
        set.optimizer = opt;
    }
    st = phf_plan(&sc, &set, &ws, &res);
    printf("status %s\n", phf_status_name(st));
    if (st != PHF_OK) return 1;
    printf("feasible %d\nfitness %.17g\nevaluations %ld\nlength %.17g\n", res.feasible, res.cost.fitness,
           res.evaluations, res.cost.length);
    return 0;
}
