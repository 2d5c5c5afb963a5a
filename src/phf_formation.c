/* phf_formation.c -- formation curvature bounds and exact per-UAV kinematics. */
#include "phf/phf_formation.h"
#include "phf_internal_formation.h"

/* m/s times 1/km = 1/(1000 s): the factor between V kappa and rad/s. */
#define M_PER_KM PHF_R(1000.0)

/* The checks of phf_uav_limits_validate (lim not NULL), naming the field at
 * fault as phf_formation_validate_named does. */
static phf_status limits_check(const phf_uav_limits *lim, const char **input)
{
    if (!phf_isfinite(lim->speed_min)) { *input = "formation.uav[].speed_min"; return PHF_E_NONFINITE; }
    if (!phf_isfinite(lim->speed_max)) { *input = "formation.uav[].speed_max"; return PHF_E_NONFINITE; }
    if (!phf_isfinite(lim->turn_rate_max)) { *input = "formation.uav[].turn_rate_max"; return PHF_E_NONFINITE; }
    if (!(lim->speed_min > PHF_R(0.0))) { *input = "formation.uav[].speed_min"; return PHF_E_BAD_ARG; }
    if (!(lim->speed_max > lim->speed_min)) { *input = "formation.uav[].speed_max"; return PHF_E_BAD_ARG; }
    if (!(lim->turn_rate_max > PHF_R(0.0))) { *input = "formation.uav[].turn_rate_max"; return PHF_E_BAD_ARG; }
    return PHF_OK;
}

phf_status phf_uav_limits_validate(const phf_uav_limits *lim)
{
    const char *input;
    if (!lim) return PHF_E_NULL;
    return limits_check(lim, &input);
}

/* The status of the first check that fails, its field into *input and its
 * slot (or -1) into *index. */
static phf_status named(const char *field, int slot, phf_status st, const char **input, int *index)
{
    *input = field;
    *index = slot;
    return st;
}

phf_status phf_formation_validate_named(const phf_formation *f, const char **input, int *index)
{
    int i, j;
    phf_real tol;
    *input = NULL;
    *index = -1;
    if (!f) return named("formation", -1, PHF_E_NULL, input, index);
    if (f->n_slots < 1) return named("formation.n_slots", -1, PHF_E_BAD_ARG, input, index);
    if (f->n_slots > PHF_MAX_SLOTS) return named("formation.n_slots", -1, PHF_E_CAPACITY, input, index);
    if (!phf_isfinite(f->speed)) return named("formation.speed", -1, PHF_E_NONFINITE, input, index);
    if (!phf_isfinite(f->safety_radius))
        return named("formation.safety_radius", -1, PHF_E_NONFINITE, input, index);
    for (i = 0; i < f->n_slots; ++i) {
        if (!phf_v2_isfinite(f->slot[i]))
            return named("formation.slot[]", i, PHF_E_NONFINITE, input, index);
    }
    for (i = 0; i < f->n_slots; ++i) {
        phf_status st = limits_check(&f->uav[i], input);
        if (st != PHF_OK) { *index = i; return st; }
    }
    if (!(f->speed > PHF_R(0.0))) return named("formation.speed", -1, PHF_E_BAD_ARG, input, index);
    if (!(f->safety_radius >= PHF_R(0.0)))
        return named("formation.safety_radius", -1, PHF_E_BAD_ARG, input, index);
    tol = f->safety_radius * (PHF_R(1.0) + PHF_R(1e-12));
    for (i = 0; i < f->n_slots; ++i) {
        if (phf_v2_norm(f->slot[i]) > tol)
            return named("formation.slot[]", i, PHF_E_BAD_ARG, input, index);
    }
    for (i = 1; i < f->n_slots; ++i) {
        for (j = 0; j < i; ++j) {
            phf_vec2 d = phf_v2_sub(f->slot[i], f->slot[j]);
            if (!(d.x < PHF_R(0.0)) && !(d.x > PHF_R(0.0)) &&
                !(d.y < PHF_R(0.0)) && !(d.y > PHF_R(0.0)))
                return named("formation.slot[]", i, PHF_E_DEGENERATE, input, index);
        }
    }
    return PHF_OK;
}

phf_status phf_formation_validate(const phf_formation *f)
{
    const char *input;
    int index;
    return phf_formation_validate_named(f, &input, &index);
}

/* Relative speed margins of a UAV flying at V_f: above = (V_max/V_f)^2 - 1,
 * below = 1 - (V_min/V_f)^2, each written as one rounded quotient of exact
 * differences' products.  Returns 0 and sets *limit when V_f is not strictly
 * inside the band. */
static int speed_margins(const phf_uav_limits *lim, phf_real vf,
                         phf_real *above, phf_real *below, int *limit)
{
    phf_real v2 = vf * vf;
    if (!(vf > lim->speed_min)) { *limit = PHF_LIMIT_SPEED_MIN; return 0; }
    if (!(vf < lim->speed_max)) { *limit = PHF_LIMIT_SPEED_MAX; return 0; }
    *above = (lim->speed_max - vf) * (lim->speed_max + vf) / v2;
    *below = (vf - lim->speed_min) * (vf + lim->speed_min) / v2;
    return 1;
}

/* A running minimum with the detail of where it comes from. */
typedef struct bound_acc {
    phf_real value;   /* < 0: nothing yet */
    int slot, limit, sign;
} bound_acc;

static void acc_init(bound_acc *a)
{
    a->value = PHF_R(-1.0);
    a->slot = -1;
    a->limit = PHF_LIMIT_NONE;
    a->sign = 0;
}

static void acc_offer(bound_acc *a, phf_real k, int slot, int limit, int sign)
{
    if (!phf_isfinite(k) || !(k >= PHF_R(0.0))) return;
    if (a->value < PHF_R(0.0) || k < a->value) {
        a->value = k;
        a->slot = slot;
        a->limit = limit;
        a->sign = sign;
    }
}

/* Linearised speed bound of one slot (the paper's C_i / |2 y_i|). */
static void linear_speed_bound(bound_acc *a, int slot, phf_vec2 p,
                               phf_real above, phf_real below)
{
    phf_real two_y = PHF_R(2.0) * phf_fabs(p.y);
    int side = p.y > PHF_R(0.0) ? 1 : -1;
    if (!(two_y > PHF_R(0.0))) return;
    /* V_min is met turning towards the slot's side, V_max turning away. */
    acc_offer(a, below / two_y, slot, PHF_LIMIT_SPEED_MIN, side);
    acc_offer(a, above / two_y, slot, PHF_LIMIT_SPEED_MAX, -side);
}

/* Exact speed bound of one slot for turns of sign `sign` (kappa = sign k,
 * k >= 0): the first k > 0 where Q(k) = 1 - 2 k y' + k^2 r^2, y' = sign y,
 * leaves [1 - below, 1 + above].  Roots in their cancellation-free forms. */
static void exact_speed_bound(bound_acc *a, int slot, phf_vec2 p, int sign,
                              phf_real above, phf_real below)
{
    phf_real yp = sign > 0 ? p.y : -p.y;
    phf_real r2 = p.x * p.x + p.y * p.y;
    phf_real d;
    if (!(r2 > PHF_R(0.0))) return;   /* the slot at the centre: Q = 1 */
    /* Q = 1 + above: r2 k^2 - 2 y' k - above = 0 has one positive root. */
    d = phf_sqrt(yp * yp + r2 * above);
    if (yp >= PHF_R(0.0)) acc_offer(a, (yp + d) / r2, slot, PHF_LIMIT_SPEED_MAX, sign);
    else acc_offer(a, above / (d - yp), slot, PHF_LIMIT_SPEED_MAX, sign);
    /* Q = 1 - below: r2 k^2 - 2 y' k + below = 0; Q decreases first only if y' > 0. */
    if (yp > PHF_R(0.0)) {
        phf_real disc = yp * yp - r2 * below;
        if (disc >= PHF_R(0.0))
            acc_offer(a, below / (yp + phf_sqrt(disc)), slot, PHF_LIMIT_SPEED_MIN, sign);
    }
}

static void fill_detail(phf_kappa_detail *detail, const bound_acc *all,
                        const bound_acc *turn, const bound_acc *speed)
{
    if (!detail) return;
    detail->slot = all->slot;
    detail->limit = all->limit;
    detail->turn_sign = all->sign;
    detail->kappa_turn = turn->value < PHF_R(0.0) ? PHF_R(0.0) : turn->value;
    detail->kappa_speed = speed->value;
}

/* Both bounds: `exact` selects the unlinearised speed condition and the
 * steady-turn rate omega / V_f instead of the paper's omega / V_max. */
static phf_status kappa_bound(const phf_formation *f, int exact,
                              phf_real *kappa, phf_kappa_detail *detail)
{
    bound_acc turn, speed, all;
    phf_status st;
    int i;
    if (!f || !kappa) return PHF_E_NULL;
    *kappa = PHF_R(0.0);
    st = phf_formation_validate(f);
    if (st != PHF_OK) return st;
    acc_init(&turn);
    acc_init(&speed);
    acc_init(&all);
    for (i = 0; i < f->n_slots; ++i) {
        const phf_uav_limits *lim = &f->uav[i];
        phf_real above = PHF_R(0.0), below = PHF_R(0.0), kt;
        int bad = PHF_LIMIT_NONE;
        if (!speed_margins(lim, f->speed, &above, &below, &bad)) {
            if (detail) {
                detail->slot = i;
                detail->limit = bad;
                detail->turn_sign = 0;
                detail->kappa_turn = PHF_R(0.0);
                detail->kappa_speed = PHF_R(0.0);
            }
            return PHF_E_INFEASIBLE;
        }
        kt = M_PER_KM * lim->turn_rate_max / (exact ? f->speed : lim->speed_max);
        acc_offer(&turn, kt, i, PHF_LIMIT_TURN_RATE, 0);
        acc_offer(&all, kt, i, PHF_LIMIT_TURN_RATE, 0);
        if (exact) {
            exact_speed_bound(&speed, i, f->slot[i], 1, above, below);
            exact_speed_bound(&speed, i, f->slot[i], -1, above, below);
            exact_speed_bound(&all, i, f->slot[i], 1, above, below);
            exact_speed_bound(&all, i, f->slot[i], -1, above, below);
        } else {
            linear_speed_bound(&speed, i, f->slot[i], above, below);
            linear_speed_bound(&all, i, f->slot[i], above, below);
        }
    }
    fill_detail(detail, &all, &turn, &speed);
    if (!(all.value > PHF_R(0.0))) return PHF_E_INFEASIBLE;
    *kappa = all.value;
    return PHF_OK;
}

phf_status phf_formation_kappa_max(const phf_formation *f, phf_real *kappa_max,
                                   phf_kappa_detail *detail)
{
    return kappa_bound(f, 0, kappa_max, detail);
}

phf_status phf_formation_kappa_exact(const phf_formation *f, phf_real *kappa,
                                     phf_kappa_detail *detail)
{
    return kappa_bound(f, 1, kappa, detail);
}

static phf_status check_kinematic_args(phf_vec2 slot, phf_real speed,
                                       const phf_centre_state *c, const phf_uav_state *out)
{
    if (!c || !out) return PHF_E_NULL;
    if (!phf_v2_isfinite(slot) || !phf_isfinite(speed) || !phf_v2_isfinite(c->pos) ||
        !phf_isfinite(c->heading) || !phf_isfinite(c->kappa) || !phf_isfinite(c->dkappa))
        return PHF_E_NONFINITE;
    if (!(speed > PHF_R(0.0))) return PHF_E_BAD_ARG;
    return PHF_OK;
}

/* c + x T + y N. */
static phf_vec2 slot_position(phf_vec2 slot, const phf_centre_state *c)
{
    phf_real s, co;
    phf_sincos(c->heading, &s, &co);
    return phf_v2(c->pos.x + slot.x * co - slot.y * s,
                  c->pos.y + slot.x * s + slot.y * co);
}

/* The UAV's velocity in the centre's frame is V_f (a T + b N); speed and
 * exact turn rate follow without trigonometry.  Returns 0 when Q <= 0 or
 * Q, the speed or the turn rate is not finite (overflow). */
static phf_real q_of(phf_vec2 slot, phf_real kappa, phf_real *a, phf_real *b)
{
    *a = PHF_R(1.0) - kappa * slot.y;   /* along T */
    *b = kappa * slot.x;                /* along N */
    return phf_uav_q(slot, kappa);      /* *a^2 + *b^2 */
}

phf_real phf_uav_speed_factor(phf_vec2 slot, phf_real kappa)
{
    return phf_sqrt(phf_uav_q(slot, kappa));
}

static int rates_unchecked(phf_vec2 slot, phf_real speed, phf_real kappa, phf_real dkappa,
                           phf_real *a, phf_real *b, phf_real *uav_speed, phf_real *turn_rate)
{
    phf_real q = q_of(slot, kappa, a, b);
    if (!(q > PHF_R(0.0)) || !phf_isfinite(q)) return 0;
    *uav_speed = speed * phf_sqrt(q);
    *turn_rate = speed * (kappa + slot.x * dkappa / q) / M_PER_KM;
    return phf_isfinite(*uav_speed) && phf_isfinite(*turn_rate);
}

int phf_uav_rates_unchecked(phf_vec2 slot, phf_real speed, phf_real kappa, phf_real dkappa,
                            phf_real *uav_speed, phf_real *turn_rate)
{
    phf_real a, b;
    return rates_unchecked(slot, speed, kappa, dkappa, &a, &b, uav_speed, turn_rate);
}

phf_status phf_uav_rates(phf_vec2 slot, phf_real speed, phf_real kappa, phf_real dkappa,
                         phf_real *uav_speed, phf_real *turn_rate)
{
    if (!uav_speed || !turn_rate) return PHF_E_NULL;
    if (!phf_v2_isfinite(slot) || !phf_isfinite(speed) || !phf_isfinite(kappa) || !phf_isfinite(dkappa))
        return PHF_E_NONFINITE;
    if (!(speed > PHF_R(0.0))) return PHF_E_BAD_ARG;
    return phf_uav_rates_unchecked(slot, speed, kappa, dkappa, uav_speed, turn_rate) ? PHF_OK
                                                                                     : PHF_E_DEGENERATE;
}

phf_status phf_uav_state_exact(phf_vec2 slot, phf_real speed, const phf_centre_state *c,
                               phf_uav_state *out)
{
    phf_real a, b, v, w;
    phf_vec2 pos;
    phf_status st = check_kinematic_args(slot, speed, c, out);
    if (st != PHF_OK) return st;
    if (!rates_unchecked(slot, speed, c->kappa, c->dkappa, &a, &b, &v, &w)) return PHF_E_DEGENERATE;
    pos = slot_position(slot, c);
    if (!phf_v2_isfinite(pos)) return PHF_E_DEGENERATE;
    out->pos = pos;
    out->heading = phf_wrap_angle(c->heading + phf_atan2(b, a));
    out->speed = v;
    out->turn_rate = w;
    return PHF_OK;
}

phf_status phf_uav_state_approx(phf_vec2 slot, phf_real speed, const phf_centre_state *c,
                                phf_uav_state *out)
{
    phf_vec2 pos;
    phf_status st = check_kinematic_args(slot, speed, c, out);
    if (st != PHF_OK) return st;
    pos = slot_position(slot, c);
    if (!phf_v2_isfinite(pos)) return PHF_E_NONFINITE;
    out->pos = pos;
    out->heading = phf_wrap_angle(c->heading);
    out->speed = speed * (PHF_R(1.0) - c->kappa * slot.y);
    out->turn_rate = speed * c->kappa / M_PER_KM;
    return PHF_OK;
}

phf_status phf_uav_limits_violation(const phf_uav_limits *lim, const phf_uav_state *s,
                                    phf_real *violation, int *limit)
{
    int which = PHF_LIMIT_SPEED_MIN;
    phf_status st;
    if (!lim || !s || !violation) return PHF_E_NULL;
    st = phf_uav_limits_validate(lim);
    if (st != PHF_OK) return st;
    if (!phf_isfinite(s->speed) || !phf_isfinite(s->turn_rate)) return PHF_E_NONFINITE;
    *violation = phf_uav_excess(lim, s->speed, s->turn_rate, &which);
    if (limit) *limit = which;
    return PHF_OK;
}

phf_real phf_uav_excess(const phf_uav_limits *lim, phf_real speed, phf_real turn_rate, int *limit)
{
    phf_real lo = (lim->speed_min - speed) / lim->speed_min;
    phf_real hi = (speed - lim->speed_max) / lim->speed_max;
    phf_real tr = (phf_fabs(turn_rate) - lim->turn_rate_max) / lim->turn_rate_max;
    phf_real worst = lo;
    *limit = PHF_LIMIT_SPEED_MIN;
    if (hi > worst) { worst = hi; *limit = PHF_LIMIT_SPEED_MAX; }
    if (tr > worst) { worst = tr; *limit = PHF_LIMIT_TURN_RATE; }
    return worst;
}

phf_status phf_formation_check(const phf_formation *f, const phf_centre_state *c,
                               phf_uav_state *states, phf_real *worst,
                               int *worst_slot, int *worst_limit)
{
    phf_real best = PHF_R(0.0);
    int i, best_slot = -1, best_limit = PHF_LIMIT_NONE;
    phf_status st;
    if (!c || !worst) return PHF_E_NULL;
    st = phf_formation_validate(f);
    if (st != PHF_OK) return st;
    for (i = 0; i < f->n_slots; ++i) {
        phf_uav_state u;
        phf_real v;
        int lim;
        st = phf_uav_state_exact(f->slot[i], f->speed, c, &u);
        if (st != PHF_OK) return st;
        st = phf_uav_limits_violation(&f->uav[i], &u, &v, &lim);
        if (st != PHF_OK) return st;
        if (states) states[i] = u;
        if (best_slot < 0 || v > best) {
            best = v;
            best_slot = i;
            best_limit = lim;
        }
    }
    *worst = best;
    if (worst_slot) *worst_slot = best_slot;
    if (worst_limit) *worst_limit = best_limit;
    return PHF_OK;
}

size_t phf_sizeof_uav_limits(void) { return sizeof(phf_uav_limits); }
size_t phf_sizeof_formation(void) { return sizeof(phf_formation); }
size_t phf_sizeof_kappa_detail(void) { return sizeof(phf_kappa_detail); }
size_t phf_sizeof_centre_state(void) { return sizeof(phf_centre_state); }
size_t phf_sizeof_uav_state(void) { return sizeof(phf_uav_state); }
