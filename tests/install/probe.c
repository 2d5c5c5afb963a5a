/* probe.c -- what a libphf build itself says about its layouts (its
 * phf_get_capacities() and phf_sizeof_*(), never this program's sizeof):
 * "max_obstacles N max_slots N scenario BYTES workspace BYTES". */
#include <stdio.h>
#include <phf/phf.h>

int main(void)
{
    phf_capacities caps;
    if (phf_get_capacities(&caps) != PHF_OK)
        return 1;
    printf("max_obstacles %d max_slots %d scenario %lu workspace %lu\n", caps.max_obstacles, caps.max_slots,
           (unsigned long)phf_sizeof_scenario(), (unsigned long)phf_sizeof_plan_workspace());
    return 0;
}
