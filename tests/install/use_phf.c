/* use_phf.c -- a consumer of an installed libphf, built with pkg-config:
 * its headers must describe the library (PHF_LAYOUT_MATCHES(), else exit 3),
 * and it plans paper pose 1's formation limits (kappa_max must be 0.45 1/km).
 * It prints the capacity PHF_MAX_OBSTACLES and sizeof(phf_plan_workspace) as
 * it sees them and as the library reports them. */
#include <stdio.h>
#include <phf/phf.h>

int main(void)
{
    phf_formation f = { 0 };
    phf_capacities caps;
    phf_real k = 0;
    phf_status st;
    int i;
    static const double slot[3][2] = { { 0.5, 0.0 }, { -0.3, 0.4 }, { -0.3, -0.4 } };
    if (phf_get_capacities(&caps) != PHF_OK)
        return 2;
    printf("use_phf: PHF_MAX_OBSTACLES %d here, %d in libphf; sizeof(phf_plan_workspace) %lu here, %lu in libphf\n",
           PHF_MAX_OBSTACLES, caps.max_obstacles, (unsigned long)sizeof(phf_plan_workspace),
           (unsigned long)phf_sizeof_plan_workspace());
    if (!PHF_LAYOUT_MATCHES()) {
        fflush(stdout);
        fprintf(stderr, "use_phf: libphf was built with other capacities than these headers\n");
        return 3;
    }
    f.n_slots = 3;
    f.speed = 100.0;
    f.safety_radius = 0.6;
    for (i = 0; i < 3; ++i) {
        f.slot[i].x = slot[i][0];
        f.slot[i].y = slot[i][1];
        f.uav[i].speed_min = 80.0;
        f.uav[i].speed_max = 125.0;
        f.uav[i].turn_rate_max = 0.1;
    }
    st = phf_formation_kappa_max(&f, &k, NULL);
    printf("libphf %s: %s, kappa_max %.17g\n", phf_version(), phf_status_name(st), (double)k);
    return (st == PHF_OK && k > 0.45 - 1e-15 && k < 0.45 + 1e-15) ? 0 : 1;
}
