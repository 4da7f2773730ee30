/* linsolve.c -- see linsolve.h. */
#include "linsolve.h"

/*@ assigns \nothing;
    ensures \result >= 0.0;
*/
static double absd(double v)
{
    return v < 0.0 ? -v : v;
}

/* PR-10: bounded loops, in-bounds accesses, status 0/1. */
int linsolve(int n, double a[LINSOLVE_MAX][LINSOLVE_MAX], double b[LINSOLVE_MAX])
{
    /*@ loop invariant 0 <= k <= n;
        loop assigns k, a[0 .. n - 1][0 .. LINSOLVE_MAX - 1], b[0 .. n - 1];
        loop variant n - k;
    */
    for (int k = 0; k < n; ++k) {
        int piv = k;
        /*@ loop invariant k + 1 <= i <= n;
            loop invariant k <= piv < i;
            loop assigns i, piv;
            loop variant n - i;
        */
        for (int i = k + 1; i < n; ++i) {
            if (absd(a[i][k]) > absd(a[piv][k])) {
                piv = i;
            }
        }
        double pv = a[piv][k];
        if (!(absd(pv) > 0.0) || pv != pv) {
            return 1;
        }
        if (piv != k) {
            /*@ loop invariant 0 <= j <= n;
                loop assigns j, a[k][0 .. LINSOLVE_MAX - 1], a[piv][0 .. LINSOLVE_MAX - 1];
                loop variant n - j;
            */
            for (int j = 0; j < n; ++j) {
                double t = a[k][j];
                a[k][j] = a[piv][j];
                a[piv][j] = t;
            }
            double t = b[k];
            b[k] = b[piv];
            b[piv] = t;
        }
        double inv = 1.0 / pv;
        /*@ loop invariant k + 1 <= i <= n;
            loop assigns i, a[k + 1 .. n - 1][0 .. LINSOLVE_MAX - 1], b[k + 1 .. n - 1];
            loop variant n - i;
        */
        for (int i = k + 1; i < n; ++i) {
            if (a[i][k] == 0.0) {
                continue; /* the RPCS Jacobian is sparse */
            }
            double f = a[i][k] * inv;
            /*@ loop invariant k <= j <= n;
                loop assigns j, a[i][k .. n - 1];
                loop variant n - j;
            */
            for (int j = k; j < n; ++j) {
                a[i][j] -= f * a[k][j];
            }
            b[i] -= f * b[k];
        }
    }
    /*@ loop invariant -1 <= k <= n - 1;
        loop assigns k, b[0 .. n - 1];
        loop variant k + 1;
    */
    for (int k = n - 1; k >= 0; --k) {
        double sum = b[k];
        /*@ loop invariant k + 1 <= j <= n;
            loop assigns j, sum;
            loop variant n - j;
        */
        for (int j = k + 1; j < n; ++j) {
            sum -= a[k][j] * b[j];
        }
        b[k] = sum / a[k][k];
    }
    return 0;
}
