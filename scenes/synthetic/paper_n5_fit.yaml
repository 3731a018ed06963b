# The paper's Table 1 fitted (tools/fit_paper_tables.py --table paper1): paper_n5's tree, the only shape drawn of the structure, at a steady-state window of 3 episodes and beta 0.01.
# X is relocatable once every object of one of its access sets was relocated.
# Figures from `qtree analyze --synthetic scenes/synthetic/paper_n5.yaml` (exhaustive search):
#   optimum: O1 -> O2 -> O3 -> T (level 4, 1 such)
#   feasible sequences xi = 10 of xi_t = 325; xi*/xi_t = 0.308%, xi/xi_t = 3.08%
# paper: the means of the paper's Table 1 (episodes, MP calls, 1st* over 50 trainings),
# printed by qtree bench beside ours
# figures (50 seeds, --steady-episodes 3 --beta 0.01): lrnd 124.9 49.0 19.7; hlrnd 128.0 49.0 15.1; heg 112.2 49.0 15.1
# mean relative error to the paper's 15.5 %, worst 44.0 %
paper: {lrnd: [144, 42, 20], hlrnd: [119, 37, 18], heg: [115, 34, 16]}
target: T
objects: [O1, O2, O3, O4, O5]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2]]
  O4: [[O1, O5]]
  O5: [[O1]]
  T: [[O3]]
