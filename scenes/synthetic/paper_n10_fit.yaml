# fitted to the paper's paper2 by tools/fit_paper_tables.py (draw 10956, seed 1)
# N = 10, xi = 20, unique optimum at level 5, 42 feasible prefixes, 270 edges
# figures (50 seeds, --steady-episodes 30 --beta 0.001): lrnd 938.9 269.7 101.3; hlrnd 895.6 268.7 61.0; heg 841.8 253.3 58.2
# mean relative error to the paper's 17.9 %, worst 34.7 %
paper: {lrnd: [1079, 236, 96], hlrnd: [1007, 218, 77], heg: [717, 188, 74]}
target: T
objects: [O1, O2, O3, O4, O5, O6, O7, O8, O9, O10]
access:
  O1: [[]]
  O2: [[O1]]
  O3: [[O2]]
  O4: [[O3]]
  O5: [[O6, O7], [O7]]
  O6: [[O1], [O1, O3]]
  O8: [[O6], [O3]]
  O9: [[O10], [O10, O2]]
  T: [[O4]]
