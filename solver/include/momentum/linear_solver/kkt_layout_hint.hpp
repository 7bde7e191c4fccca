#pragma once
// What our KKT solver (the MA27 interface of libhsl.so, solver/src/linear_solver/) may know about
// the matrix Ipopt hands it: Ipopt's augmented system is [x, s | y_c, y_d], constraint rows last.
// The hint holds for the calling thread, which is the thread Ipopt factorizes on.
namespace momentum::linear_solver {

// While alive, matrices analysed on this thread have `constraint_rows` constraint rows last.
class KktLayoutHint {
 public:
  explicit KktLayoutHint(int constraint_rows);
  ~KktLayoutHint();
  KktLayoutHint(const KktLayoutHint&) = delete;
  KktLayoutHint& operator=(const KktLayoutHint&) = delete;

 private:
  int previous_;
};

// The number of constraint rows the calling thread's hint gives (0: none).
int hintedConstraintRows();

}  // namespace momentum::linear_solver
