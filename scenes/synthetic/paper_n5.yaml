# Synthetic scenario after the paper's scenario 1: N = 5 obstacles.
# X is relocatable once every object of one of its access sets was relocated.
# Figures from `qtree analyze --synthetic scenes/synthetic/paper_n5.yaml` (exhaustive search):
#   optimum: O1 -> O2 -> O3 -> T (level 4, 1 such)
#   feasible sequences xi = 10 of xi_t = 325; xi*/xi_t = 0.308%, xi/xi_t = 3.08%
# paper: the means of the paper's Table 1 (episodes, MP calls, 1st* over 50 trainings),
# printed by qtree bench beside ours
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
