# tcva tune: best of 6 evaluations (objective 209.66666666666666), LN_BOBYQA
plan:
  cem:
    init_std: 0.775
    elite_fraction: 0.05
