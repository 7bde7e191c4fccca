#pragma once
// What our KKT solver (the MA27 interface of libhsl.so, solver/src/linear_solver/) may know about
// the matrix Ipopt hands it, and what it may use: Ipopt's augmented system is [x, s | y_c, y_d],
// constraint rows last; a second thread may take half of each factorization. The hint holds for the
// calling thread, which is the thread Ipopt factorizes on.
namespace momentum::linear_solver {

// Runs task(context, 0) on the calling thread and task(context, 1) on another at the same time, and
// returns when both are done. `run` is null when there is no other thread.
struct ForkJoin {
  using Task = void (*)(void* context, int part);
  void (*run)(void* owner, Task task, void* context) = nullptr;
  void* owner = nullptr;
};

// While alive, matrices analysed on this thread have `constraint_rows` constraint rows last, and
// factorizations on it run their two independent halves through `fork_join` (when it has a run).
class KktLayoutHint {
 public:
  explicit KktLayoutHint(int constraint_rows, ForkJoin fork_join = {});
  ~KktLayoutHint();
  KktLayoutHint(const KktLayoutHint&) = delete;
  KktLayoutHint& operator=(const KktLayoutHint&) = delete;

 private:
  int previous_rows_;
  ForkJoin previous_fork_join_;
};

// The number of constraint rows the calling thread's hint gives (0: none).
int hintedConstraintRows();
// The calling thread's hinted second thread (run is null: none).
ForkJoin hintedForkJoin();

}  // namespace momentum::linear_solver
