#pragma once
// The interface our KKT solver exports (libhsl.so): HSL MA27's Fortran routines, 1-based triplets
// of either triangle, as Ipopt 3.11's Ma27TSolverInterface calls them. Arrays as in MA27:
// ICNTL[30], CNTL[5], INFO[20]; IKEEP[3N] carries the analysis to the factorization, IW and A hold
// the factorization, and INFO(5) / INFO(6) of the analysis give the sizes of A and IW it needs.
extern "C" {
void ma27id_(int* icntl, double* cntl);
void ma27ad_(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep, int* iw1, int* nsteps,
             int* iflag, int* icntl, double* cntl, int* info, double* ops);
void ma27bd_(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw, int* ikeep,
             int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl, int* info);
void ma27cd_(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs, int* iw1, int* nsteps,
             int* icntl, double* cntl);
}
