/*
 * linsolve.h -- dense n x n linear solve for the linearly-implicit Euler
 * steps (n <= LINSOLVE_MAX). Gaussian elimination with partial pivoting,
 * bounded loops, no heap.
 */
#ifndef SKIDPROOF_LINSOLVE_H
#define SKIDPROOF_LINSOLVE_H

#define LINSOLVE_MAX 5

/* Solve a x = b in place (a is destroyed, b becomes x). Returns 0, or 1 when
 * a pivot is zero or not finite. */
/*@ requires 1 <= n <= LINSOLVE_MAX;
    requires \valid(a + (0 .. n - 1)) && \valid(b + (0 .. n - 1));
    requires \separated(a + (0 .. n - 1), b + (0 .. n - 1));
    assigns a[0 .. n - 1][0 .. LINSOLVE_MAX - 1], b[0 .. n - 1];
    ensures PR_10_linsolve_status: \result == 0 || \result == 1;
*/
int linsolve(int n, double a[LINSOLVE_MAX][LINSOLVE_MAX], double b[LINSOLVE_MAX]);

#endif /* SKIDPROOF_LINSOLVE_H */
