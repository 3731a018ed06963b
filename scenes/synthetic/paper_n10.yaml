# Synthetic scenario after the paper's scenario 2: N = 10 obstacles.
# X is relocatable once every object of one of its access sets was relocated.
# Figures from `qtree analyze --synthetic scenes/synthetic/paper_n10.yaml` (exhaustive search):
#   optimum: O1 -> O2 -> O3 -> O4 -> T (level 5, 1 such)
#   feasible sequences xi = 20 of xi_t = 9.8641e+06; xi*/xi_t = 1.01e-05%, xi/xi_t = 0.000203%
# paper: the means of the paper's Table 2 (episodes, MP calls, 1st* over 50 trainings),
# printed by qtree bench beside ours
paper: {lrnd: [1079, 236, 96], hlrnd: [1007, 218, 77], heg: [717, 188, 74]}
target: T
objects: [O1, O2, O3, O4, O5, O6, O7, O8, O9, O10]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2]]
  O4: [[O3]]
  O5: [[O6]]
  O6: [[O8]]
  O8: [[O3]]
  O9: [[O4, O6]]
  T: [[O4]]
