# tcva tune: best of 6 evaluations (objective 197), LN_BOBYQA
plan:
  cem:
    init_std: 0.5
    elite_fraction: 0.01
