# Synthetic scenario after the paper's scenario 3: N = 15 obstacles.
# X is relocatable once every object of one of its access sets was relocated.
# Figures from `qtree analyze --synthetic scenes/synthetic/paper_n15.yaml` (exhaustive search):
#   optimum: O1 -> O2 -> O3 -> O4 -> O5 -> T (level 6, 1 such)
#   feasible sequences xi = 20 of xi_t = 3.55463e+12; xi*/xi_t = 2.81e-11%, xi/xi_t = 5.63e-10%
# paper: the means of the paper's Table 3 (episodes, MP calls, 1st* over 50 trainings),
# printed by qtree bench beside ours
paper: {lrnd: [3496, 665, 181], hlrnd: [2868, 588, 160], heg: [1189, 331, 156]}
target: T
objects: [O1, O2, O3, O4, O5, O6, O7, O8, O9, O10, O11, O12, O13, O14, O15]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2]]
  O4: [[O3]]
  O5: [[O4]]
  O7: [[O2, O13]]
  O8: [[O5, O15]]
  O10: [[O1]]
  O12: [[O9, O10]]
  O14: [[O4]]
  O15: [[O8]]
  T: [[O5], [O2, O11, O15]]
