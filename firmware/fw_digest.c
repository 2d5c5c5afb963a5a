/*
 * fw_digest.c -- the determinism probe of `make cross-test`.
 *
 * One program, built twice: for the host and, with startup.s and
 * mps2_an500.ld, as a bare-metal Cortex-M7 image run under QEMU.  It runs
 * parts of libphf on fixed inputs and prints, for each, a digest of every
 * output bit.  The test passes only when both builds print the same
 * digest lines, bit for bit.  Lines starting with '#' are information that
 * may differ between the targets (stack use, sizes) and are not compared.
 *
 * Probes: the elementary functions over many arguments, PCG32, exact
 * predicates and Delaunay triangulations (random, cocircular grid), the
 * formation's curvature bounds and exact per-UAV states, certified
 * curvature/speed/turn-rate checks of PH segments, Floyd-Warshall and
 * Dijkstra, MHPSGA and its -div variant on Rosenbrock, and -- when the
 * planner is part of the build (FW_HAVE_PLAN) -- a full plan of paper pose 1
 * from the scenario compiled in as C data (tools/scenario2c.py): status,
 * every waypoint, every control point, the costs, the evaluations.
 *
 * Every workspace is `static` (in .bss): no heap, no large stack frames.
 * Exit status 0 when every call returned what it should; the digests are
 * printed either way.
 */
#include <stdint.h>
#include <string.h>
#include "phf/phf.h"
#include "phf/phf_delaunay.h"
#include "phf/phf_formation.h"
#include "phf/phf_graph.h"
#include "phf/phf_optim.h"
#include "phf/phf_predicates.h"
#include "phf/phf_verify.h"
#include "fw_io.h"
#include "fw_target.h"
#ifdef FW_HAVE_PLAN
#include "phf/phf_plan.h"
#include "paper_scenarios.h"
#endif

/* Results of the calls that must succeed: counted, reported at the end. */
typedef struct fw_tally { int calls, failures; } fw_tally;

static void expect(fw_tally *t, const char *what, phf_status got, phf_status want)
{
    t->calls += 1;
    if (got != want) {
        t->failures += 1;
        fw_puts("# FAIL "); fw_puts(what); fw_puts(": ");
        fw_puts(phf_status_name(got)); fw_puts(" expected "); fw_puts(phf_status_name(want));
        fw_puts("\n");
    }
}

/* A random point with x drawn before y.  Never write
 * phf_v2(phf_rng_range(...), phf_rng_range(...)): C leaves the order in
 * which function arguments are evaluated unspecified, and GCC for x86-64
 * and for ARM really do evaluate them in opposite orders (this probe
 * caught exactly that). */
static phf_vec2 rand_point(phf_rng *rng, phf_real x0, phf_real x1, phf_real y0, phf_real y1)
{
    phf_vec2 p;
    p.x = phf_rng_range(rng, x0, x1);
    p.y = phf_rng_range(rng, y0, y1);
    return p;
}

/* ---- Elementary functions ------------------------------------------------ */
static void probe_math(fw_tally *t)
{
    /* Argument ranges: the planner's headings, moderate and large angles,
     * tiny ones (the polynomial kernels' x ~ 0 path), reduction limits. */
    static const phf_real span[] = { PHF_R(3.5), PHF_R(100.0), PHF_R(1e5), PHF_R(1e-7), PHF_R(8e5) };
    static const phf_real special[] = {
        PHF_R(0.0), PHF_R(-0.0), PHF_R(1e-300), PHF_R(4.9406564584124654e-324), PHF_R(1.0),
        PHF_PI, -PHF_PI, PHF_HALF_PI, PHF_TWO_PI, PHF_R(0.78539816339744828), PHF_R(2.356194490192345),
        PHF_R(1e6), PHF_R(1e22), PHF_R(1e300), PHF_R(1.7976931348623157e308) };
    fw_hash hs, hc, hsc, ha, hw, hq;
    phf_rng rng;
    int r, i, j;
    fw_hash_init(&hs); fw_hash_init(&hc); fw_hash_init(&hsc);
    fw_hash_init(&ha); fw_hash_init(&hw); fw_hash_init(&hq);
    phf_rng_seed(&rng, 2024u, 10u);
    for (r = 0; r < (int)(sizeof span / sizeof span[0]); ++r) {
        for (i = 0; i < 2000; ++i) {
            phf_real x = phf_rng_range(&rng, -span[r], span[r]);
            phf_real y = phf_rng_range(&rng, -span[r], span[r]);
            phf_real s, c;
            fw_hash_real(&hs, phf_sin(x));
            fw_hash_real(&hc, phf_cos(x));
            phf_sincos(x, &s, &c);
            fw_hash_real(&hsc, s); fw_hash_real(&hsc, c);
            fw_hash_real(&ha, phf_atan2(y, x));
            fw_hash_real(&hw, phf_wrap_angle(x * PHF_R(7.0)));
            fw_hash_real(&hq, phf_sqrt(phf_fabs(x * y)));
            fw_hash_real(&hq, phf_floor(x));
        }
    }
    for (i = 0; i < (int)(sizeof special / sizeof special[0]); ++i) {
        for (j = 0; j < 2; ++j) {
            phf_real x = j ? -special[i] : special[i], s, c;
            int k;
            fw_hash_real(&hs, phf_sin(x));
            fw_hash_real(&hc, phf_cos(x));
            phf_sincos(x, &s, &c);
            fw_hash_real(&hsc, s); fw_hash_real(&hsc, c);
            fw_hash_real(&hw, phf_wrap_angle(x));
            for (k = 0; k < (int)(sizeof special / sizeof special[0]); ++k) {
                fw_hash_real(&ha, phf_atan2(x, special[k]));
                fw_hash_real(&ha, phf_atan2(x, -special[k]));
            }
        }
    }
    {   /* Non-finite arguments: NaN from sin/cos, Annex F from atan2. */
        volatile phf_real zero = PHF_R(0.0);
        phf_real inf = PHF_R(1.0) / zero, nan = zero / zero;
        fw_hash_real(&hs, phf_sin(inf)); fw_hash_real(&hs, phf_sin(nan));
        fw_hash_real(&hc, phf_cos(-inf)); fw_hash_real(&hc, phf_cos(nan));
        fw_hash_real(&ha, phf_atan2(inf, inf)); fw_hash_real(&ha, phf_atan2(-inf, inf));
        fw_hash_real(&ha, phf_atan2(inf, -inf)); fw_hash_real(&ha, phf_atan2(PHF_R(1.0), -inf));
        fw_hash_real(&ha, phf_atan2(-zero, -PHF_R(1.0))); fw_hash_real(&ha, phf_atan2(nan, PHF_R(1.0)));
    }
    fw_put_hash("D math.sin", &hs);
    fw_put_hash("D math.cos", &hc);
    fw_put_hash("D math.sincos", &hsc);
    fw_put_hash("D math.atan2", &ha);
    fw_put_hash("D math.wrap_angle", &hw);
    fw_put_hash("D math.sqrt_floor", &hq);
    t->calls += 1;
}

/* ---- PCG32 and exact predicates ----------------------------------------- */
static void probe_rng_predicates(fw_tally *t)
{
    fw_hash hr, hp;
    phf_rng rng;
    int i;
    fw_hash_init(&hr); fw_hash_init(&hp);
    phf_rng_seed(&rng, 42u, 54u);
    for (i = 0; i < 1000; ++i) {
        fw_hash_u64(&hr, phf_rng_next(&rng));
        fw_hash_u64(&hr, phf_rng_below(&rng, 1000u + (uint32_t)i));
        fw_hash_real(&hr, phf_rng_uniform(&rng));
    }
    for (i = 0; i < 2000; ++i) {
        /* Nearly degenerate configurations: c and d close to the line ab
         * and to the circle abc, where a floating-point test would guess. */
        phf_vec2 a = rand_point(&rng, -1.0, 1.0, -1.0, 1.0);
        phf_vec2 b = rand_point(&rng, -1.0, 1.0, -1.0, 1.0);
        phf_real u = phf_rng_range(&rng, -2.0, 2.0);
        phf_real eps = PHF_R(1e-17) * phf_rng_range(&rng, -1.0, 1.0);
        phf_vec2 c = phf_v2(a.x + u * (b.x - a.x) + eps, a.y + u * (b.y - a.y));
        phf_vec2 d = phf_v2(a.x + b.x - c.x, a.y + b.y - c.y - eps);
        int so = 0, si = 0, sp = 0;
        expect(t, "phf_orient2d", phf_orient2d(a, b, c, &so), PHF_OK);
        expect(t, "phf_incircle", phf_incircle(a, b, c, d, &si), PHF_OK);
        expect(t, "phf_incircle_perturbed", phf_incircle_perturbed(a, b, c, d, &sp), PHF_OK);
        fw_hash_int(&hp, so); fw_hash_int(&hp, si); fw_hash_int(&hp, sp);
    }
    fw_put_hash("D rng.pcg32", &hr);
    fw_put_hash("D predicates", &hp);
}

/* ---- Delaunay ------------------------------------------------------------ */
static void hash_delaunay(fw_hash *h, const phf_delaunay *dt)
{
    int i;
    fw_hash_int(h, dt->n_points); fw_hash_int(h, dt->n_triangles);
    fw_hash_int(h, dt->n_edges); fw_hash_int(h, dt->n_duplicates); fw_hash_int(h, dt->dim);
    for (i = 0; i < 3 * dt->n_triangles; ++i) { fw_hash_int(h, dt->tri[i]); fw_hash_int(h, dt->adj[i]); }
    for (i = 0; i < 2 * dt->n_edges; ++i) fw_hash_int(h, dt->edges[i]);
    for (i = 0; i < dt->n_points; ++i) fw_hash_int(h, dt->dup_of[i]);
}

static void probe_delaunay(fw_tally *t)
{
    static phf_delaunay dt;
    static phf_vec2 pts[PHF_DT_MAX_POINTS];
    fw_hash h;
    phf_rng rng;
    int i, n;
    phf_rng_seed(&rng, 77u, 3u);
    /* Random points in the paper's area (km). */
    fw_hash_init(&h);
    n = 200;
    for (i = 0; i < n; ++i) pts[i] = rand_point(&rng, 0.0, 130.0, 0.0, 90.0);
    expect(t, "phf_delaunay_build(random)", phf_delaunay_build(&dt, pts, n), PHF_OK);
    expect(t, "phf_delaunay_validate(random)", phf_delaunay_validate(&dt), PHF_OK);
    hash_delaunay(&h, &dt);
    fw_put_hash("D delaunay.random", &h);
    /* A 14 x 9 grid with spacing 10 km and duplicates: every square is
     * cocircular, so the symbolic perturbation decides. */
    fw_hash_init(&h);
    n = 0;
    for (i = 0; i < 14 * 9; ++i) pts[n++] = phf_v2(PHF_R(10.0) * (phf_real)(i % 14), PHF_R(10.0) * (phf_real)(i / 14));
    for (i = 0; i < 10; ++i) pts[n++] = pts[(i * 37) % (14 * 9)];
    expect(t, "phf_delaunay_build(grid)", phf_delaunay_build(&dt, pts, n), PHF_OK);
    expect(t, "phf_delaunay_validate(grid)", phf_delaunay_validate(&dt), PHF_OK);
    hash_delaunay(&h, &dt);
    fw_put_hash("D delaunay.grid", &h);
}

/* ---- Formation ------------------------------------------------------------
 * The paper's three-UAV formation (FORMATS.md / paper-pose*.json). */
static void paper_formation(phf_formation *f)
{
    int i;
    memset(f, 0, sizeof *f);
    f->n_slots = 3;
    f->slot[0] = phf_v2(0.5, 0.0);
    f->slot[1] = phf_v2(-0.3, 0.4);
    f->slot[2] = phf_v2(-0.3, -0.4);
    for (i = 0; i < 3; ++i) {
        f->uav[i].speed_min = PHF_R(80.0);
        f->uav[i].speed_max = PHF_R(125.0);
        f->uav[i].turn_rate_max = PHF_R(0.1);
    }
    f->speed = PHF_R(100.0);
    f->safety_radius = PHF_R(0.6);
}

static void hash_detail(fw_hash *h, phf_real kappa, const phf_kappa_detail *d)
{
    fw_hash_real(h, kappa);
    fw_hash_int(h, d->slot); fw_hash_int(h, d->limit); fw_hash_int(h, d->turn_sign);
    fw_hash_real(h, d->kappa_turn); fw_hash_real(h, d->kappa_speed);
}

static void probe_formation(fw_tally *t)
{
    phf_formation f;
    phf_kappa_detail det;
    phf_real kappa;
    phf_rng rng;
    fw_hash hk, hs;
    int i;
    fw_hash_init(&hk); fw_hash_init(&hs);
    paper_formation(&f);
    expect(t, "phf_formation_kappa_max", phf_formation_kappa_max(&f, &kappa, &det), PHF_OK);
    hash_detail(&hk, kappa, &det);
    expect(t, "phf_formation_kappa_exact", phf_formation_kappa_exact(&f, &kappa, &det), PHF_OK);
    hash_detail(&hk, kappa, &det);
    phf_rng_seed(&rng, 5u, 8u);
    for (i = 0; i < 500; ++i) {
        phf_centre_state c;
        phf_uav_state st[PHF_MAX_SLOTS];
        phf_real worst = PHF_R(0.0);
        int ws = -1, wl = -1, k;
        phf_status s;
        c.pos = rand_point(&rng, 0.0, 130.0, 0.0, 90.0);
        c.heading = phf_rng_range(&rng, -PHF_PI, PHF_PI);
        c.kappa = phf_rng_range(&rng, -0.8, 0.8);
        c.dkappa = phf_rng_range(&rng, -0.2, 0.2);
        memset(st, 0, sizeof st);
        s = phf_formation_check(&f, &c, st, &worst, &ws, &wl);
        fw_hash_int(&hs, s);
        if (s == PHF_OK) {
            fw_hash_real(&hs, worst); fw_hash_int(&hs, ws); fw_hash_int(&hs, wl);
            for (k = 0; k < f.n_slots; ++k) {
                fw_hash_real(&hs, st[k].pos.x); fw_hash_real(&hs, st[k].pos.y);
                fw_hash_real(&hs, st[k].heading); fw_hash_real(&hs, st[k].speed);
                fw_hash_real(&hs, st[k].turn_rate);
            }
        }
    }
    t->calls += 1;
    fw_put_hash("D formation.kappa", &hk);
    fw_put_hash("D formation.states", &hs);
}

/* ---- Certified PH checks --------------------------------------------------- */
static void hash_check(fw_hash *h, phf_status s, const phf_check *c)
{
    fw_hash_int(h, s);
    if (s != PHF_OK) return;
    fw_hash_int(h, c->ok); fw_hash_int(h, c->which); fw_hash_int(h, c->decided);
    fw_hash_real(h, c->t); fw_hash_real(h, c->value); fw_hash_real(h, c->limit);
}

static void probe_verify(fw_tally *t)
{
    phf_formation f;
    phf_rng rng;
    fw_hash h;
    int i, k;
    paper_formation(&f);
    fw_hash_init(&h);
    phf_rng_seed(&rng, 9u, 4u);
    for (i = 0; i < 60; ++i) {
        /* Preimage w of a segment about 10-30 km long: |w|^2 ~ length. */
        phf_vec2 w[3];
        phf_check c;
        phf_real kap = PHF_R(0.0), spd = PHF_R(0.0), om = PHF_R(0.0);
        for (k = 0; k < 3; ++k) w[k] = rand_point(&rng, 2.5, 5.0, -1.5, 1.5);
        memset(&c, 0, sizeof c);
        hash_check(&h, phf_verify_curvature(w, PHF_R(0.45), &c), &c);
        for (k = 0; k < f.n_slots; ++k) {
            memset(&c, 0, sizeof c);
            hash_check(&h, phf_verify_uav(w, f.slot[k], f.speed, f.uav[k].speed_min, f.uav[k].speed_max,
                                          f.uav[k].turn_rate_max, &c), &c);
        }
        expect(t, "phf_verify_eval", phf_verify_eval(w, f.slot[1], f.speed, PHF_R(0.375), &kap, &spd, &om), PHF_OK);
        fw_hash_real(&h, kap); fw_hash_real(&h, spd); fw_hash_real(&h, om);
    }
    fw_put_hash("D verify", &h);
}

/* ---- Shortest paths -------------------------------------------------------- */
static void probe_graph(fw_tally *t)
{
    static phf_apsp apsp;
    static phf_sssp sssp;
    static phf_real cost[60 * 60];
    phf_vec2 v[60];
    phf_rng rng;
    fw_hash h;
    int n = 60, i, j, path[PHF_MAX_GRAPH_VERTICES], len = 0;
    fw_hash_init(&h);
    phf_rng_seed(&rng, 31u, 2u);
    for (i = 0; i < n; ++i) v[i] = rand_point(&rng, 0.0, 130.0, 0.0, 90.0);
    for (i = 0; i < n; ++i)
        for (j = 0; j < n; ++j) {
            phf_real d = phf_v2_norm(phf_v2_sub(v[i], v[j]));
            cost[i * n + j] = d < PHF_R(35.0) ? d * (PHF_R(1.0) + PHF_R(0.1) * phf_sin(d)) : PHF_GRAPH_NO_EDGE;
        }
    expect(t, "phf_floyd_warshall", phf_floyd_warshall(n, cost, &apsp), PHF_OK);
    for (i = 0; i < n * n; ++i) { fw_hash_real(&h, apsp.dist[i]); fw_hash_int(&h, apsp.next[i]); }
    expect(t, "phf_apsp_path", phf_apsp_path(&apsp, 0, n - 1, path, PHF_MAX_GRAPH_VERTICES, &len), PHF_OK);
    for (i = 0; i < len; ++i) fw_hash_int(&h, path[i]);
    expect(t, "phf_dijkstra", phf_dijkstra(n, cost, 0, &sssp), PHF_OK);
    for (i = 0; i < n; ++i) { fw_hash_real(&h, sssp.dist[i]); fw_hash_int(&h, sssp.prev[i]); }
    fw_put_hash("D graph", &h);
}

/* ---- MHPSGA on Rosenbrock ---------------------------------------------------- */
static phf_real rosenbrock_fitness(const phf_real *x, int dim, void *data)
{
    phf_real f = PHF_R(0.0);
    int i;
    (void)data;
    for (i = 0; i + 1 < dim; ++i) {
        phf_real a = x[i + 1] - x[i] * x[i], b = PHF_R(1.0) - x[i];
        f += PHF_R(100.0) * a * a + b * b;
    }
    return PHF_R(1.0) / (PHF_R(1.0) + f);
}

static void probe_optim(fw_tally *t)
{
    static phf_opt_workspace ws;
    static phf_opt_problem pb;
    static phf_opt_result res;
    static const char *const tags[2] = { "D optim.mhpsga", "D optim.mhpsga-div" };
    static const int which[2] = { 0, 2 };
    phf_opt_settings set;
    phf_optimizer opt;
    int v, j;
    for (v = 0; v < 2; ++v) {
        fw_hash h;
        phf_status s;
        fw_hash_init(&h);
        memset(&pb, 0, sizeof pb);
        pb.dim = 4;
        for (j = 0; j < pb.dim; ++j) { pb.lower[j] = PHF_R(-2.0); pb.upper[j] = PHF_R(2.0); }
        pb.fitness = rosenbrock_fitness;
        pb.seed = 11u;
        expect(t, "phf_opt_settings_default", phf_opt_settings_default(&set), PHF_OK);
        expect(t, "phf_opt_builtin", phf_opt_builtin(which[v], &opt), PHF_OK);
        s = phf_opt_run(&opt, &pb, &set, &ws, &res);
        expect(t, "phf_opt_run", s, PHF_OK);
        fw_hash_int(&h, s);
        for (j = 0; j < res.dim; ++j) fw_hash_real(&h, res.x[j]);
        fw_hash_real(&h, res.fitness);
        fw_hash_int(&h, res.evaluations); fw_hash_int(&h, res.generations); fw_hash_int(&h, res.termination);
        for (j = 0; j < res.generations && j < PHF_MAX_GENERATIONS; ++j) {
            fw_hash_real(&h, res.history[j]); fw_hash_real(&h, res.diversity[j]);
        }
        fw_put_hash(tags[v], &h);
        fw_put_hex("D optim.fitness_bits", fw_bits(res.fitness));
    }
}

#ifdef FW_HAVE_PLAN
/* ---- The plan of paper pose 1, and a budgeted warm-started replan ------- */
static phf_plan_workspace g_ws;       /* in .bss: no heap, no big stack frame */
static phf_plan_result g_res, g_res2;
static phf_scenario g_sc;
static phf_plan_settings g_set;
static phf_waypoint g_warm[PHF_MAX_WAYPOINTS];

/* phf_plan with the target's measurements around it. */
static phf_status timed_plan(const phf_plan_settings *set, phf_plan_result *res, long *ticks, long *stack)
{
    phf_status s;
    fw_ticks_start();
    fw_stack_paint();
    *ticks = fw_ticks();
    s = phf_plan(&g_sc, set, &g_ws, res);
    *ticks = fw_ticks() - *ticks;
    *stack = fw_stack_peak();
    return s;
}

/* "<p>.<what>[<i>]" into tag (>= 64 bytes); k < 0: no second index. */
static const char *tag_of(char *tag, const char *p, const char *what, int i, int k)
{
    char b[24];
    strcpy(tag, "D "); strcat(tag, p); strcat(tag, what);
    strcat(tag, "["); strcat(tag, fw_dec(b, i)); strcat(tag, "]");
    if (k >= 0) { strcat(tag, ".p["); strcat(tag, fw_dec(b, k)); strcat(tag, "]"); }
    return tag;
}

/* Digest lines of a plan: status, verdict, costs, every waypoint, every
 * control point's bits, the convergence history. */
static void digest_plan(const char *p, phf_status s, const phf_plan_result *r)
{
    char tag[64], b[24];
    fw_hash h;
    int i, k;
    strcpy(tag, "D "); strcat(tag, p);
    fw_puts(tag); fw_puts(".status "); fw_puts(phf_status_name(s)); fw_puts("\n");
    if (s != PHF_OK) return;
    fw_puts(tag); fw_put_dec(".feasible", r->feasible);
    fw_puts(tag); fw_put_dec(".violation", (long)r->violation.which);
    fw_puts(tag); fw_put_dec(".evaluations", r->evaluations);
    fw_puts(tag); fw_put_dec(".warm_start_used", r->warm_start_used);
    fw_puts(tag); fw_put_hex(".kappa_max", fw_bits(r->kappa_max));
    fw_puts(tag); fw_put_hex(".fitness", fw_bits(r->cost.fitness));
    fw_puts(tag); fw_put_hex(".length", fw_bits(r->cost.length));
    fw_puts(tag); fw_put_hex(".bending", fw_bits(r->cost.bending));
    fw_puts(tag); fw_put_hex(".radar", fw_bits(r->cost.radar));
    fw_puts(tag); fw_put_hex(".penalty", fw_bits(r->cost.penalty));
    fw_puts(tag); fw_put_dec(".waypoints", r->n_waypoints);
    for (i = 0; i < r->n_waypoints && i < PHF_MAX_WAYPOINTS; ++i) {
        fw_hash_init(&h);
        fw_hash_real(&h, r->waypoint[i].x); fw_hash_real(&h, r->waypoint[i].y);
        fw_hash_real(&h, r->waypoint[i].heading); fw_hash_real(&h, r->waypoint[i].m);
        fw_put_hash(tag_of(tag, p, ".waypoint", i, -1), &h);
    }
    for (i = 0; i < r->n_segments && i < PHF_MAX_SEGMENTS; ++i) {
        for (k = 0; k < 6; ++k) {
            fw_puts(tag_of(tag, p, ".segment", i, k));
            fw_puts(" "); fw_puts(fw_hex(b, fw_bits(r->segment[i].p[k].x)));
            fw_puts(" "); fw_puts(fw_hex(b, fw_bits(r->segment[i].p[k].y))); fw_puts("\n");
        }
    }
    fw_hash_init(&h);
    for (i = 0; i < 2; ++i)
        for (k = 0; k < r->n_conv[i] && k < PHF_MAX_GENERATIONS; ++k) fw_hash_real(&h, r->conv[i][k]);
    strcpy(tag, "D "); strcat(tag, p); strcat(tag, ".convergence");
    fw_put_hash(tag, &h);
}

static void info(const char *what, long v, const char *unit)
{
    char b[24];
    fw_puts("# "); fw_puts(what); fw_puts(" "); fw_puts(fw_dec(b, v)); fw_puts(unit); fw_puts("\n");
}

#define REPLAN_BUDGET 1500L   /* fitness evaluations per stage */

static void probe_plan(fw_tally *t)
{
    phf_plan_settings set2;
    phf_ph5_point pt;
    phf_status s;
    long ticks = 0, stack = 0;
    int i, n = 0;

    paper_pose_0(&g_sc, &g_set);
    s = timed_plan(&g_set, &g_res, &ticks, &stack);
    expect(t, "phf_plan(paper-pose1)", s, PHF_OK);
    digest_plan("plan", s, &g_res);
    info("plan: stack high-water mark (phf_plan and below)", stack, " bytes");
    info("plan: timer ticks (x40 = Thumb-2 instructions under qemu -icount shift=0)", ticks, "");
    info("plan: workspace", (long)sizeof g_ws, " bytes");
    if (s != PHF_OK || g_res.n_waypoints < 2) return;

    /* Replan from 10 km along the first segment (or its end), warm-started
     * from the rest of the plan, with an evaluation budget. */
    expect(t, "phf_ph5_eval_at_length",
           phf_ph5_eval_at_length(&g_res.segment[0], phf_min(PHF_R(10.0), g_res.segment[0].length), &pt), PHF_OK);
    g_sc.start.x = pt.pos.x; g_sc.start.y = pt.pos.y; g_sc.start.heading = pt.heading;
    g_warm[n].x = pt.pos.x; g_warm[n].y = pt.pos.y; g_warm[n].heading = pt.heading;
    g_warm[n++].m = g_res.waypoint[0].m;
    for (i = 1; i < g_res.n_waypoints; ++i) g_warm[n++] = g_res.waypoint[i];
    set2 = g_set;
    set2.warm_start = g_warm;
    set2.n_warm_start = n;
    set2.max_evaluations = REPLAN_BUDGET;
    s = timed_plan(&set2, &g_res2, &ticks, &stack);
    expect(t, "phf_plan(replan)", s, PHF_OK);
    /* The budget holds: at most REPLAN_BUDGET evaluations in each stage. */
    expect(t, "replan within budget", g_res2.evaluations <= 2 * REPLAN_BUDGET ? PHF_OK : PHF_E_CAPACITY, PHF_OK);
    digest_plan("replan", s, &g_res2);
    info("replan: stack high-water mark", stack, " bytes");
    info("replan: timer ticks (x40 = Thumb-2 instructions under qemu -icount shift=0)", ticks, "");

#if PHF_WITH_G2
    /* A curvature-continuous (G2, triarc legs with the G3 rate solve) plan,
     * 10 generations to keep the emulated run short (a G1-only core,
     * -DPHF_WITH_G2=0, refuses it: nothing to digest there). */
    paper_pose_0(&g_sc, &g_set);
    g_set.continuity = PHF_CONTINUITY_G2;
    g_set.opt.generations = 10;
    s = timed_plan(&g_set, &g_res2, &ticks, &stack);
    expect(t, "phf_plan(paper-pose1, G2)", s, PHF_OK);
    digest_plan("plan_g2", s, &g_res2);
    info("plan G2: stack high-water mark", stack, " bytes");
#endif
}
#endif

/* Startup check: an initialised variable (in .data, whose initial image
 * startup.s copies from code memory: QEMU loads it only there) and a zeroed
 * one (in .bss).  Not constant, so the compiler cannot fold them. */
static volatile uint32_t fw_data_probe = 0x600dda7au;
static volatile uint32_t fw_bss_probe;

int main(void)
{
    fw_tally t = { 0, 0 };
    fw_puts("# libphf firmware digest, ");
#if defined(__arm__)
    fw_puts("Cortex-M7 (arm-none-eabi, QEMU mps2-an500)\n");
#else
    fw_puts("host\n");
#endif
    fw_puts("D version "); fw_puts(phf_version()); fw_puts("\n");
    expect(&t, ".data copied, .bss cleared",
           fw_data_probe == 0x600dda7au && fw_bss_probe == 0u ? PHF_OK : PHF_E_BAD_ARG, PHF_OK);
    probe_math(&t);
    probe_rng_predicates(&t);
    probe_delaunay(&t);
    probe_formation(&t);
    probe_verify(&t);
    probe_graph(&t);
    probe_optim(&t);
#ifdef FW_HAVE_PLAN
    probe_plan(&t);
#else
    fw_puts("# plan: phf_plan not in this build yet\n");
#endif
    fw_put_dec("D calls", t.calls);
    fw_put_dec("D failures", t.failures);
    return t.failures == 0 ? 0 : 1;
}
