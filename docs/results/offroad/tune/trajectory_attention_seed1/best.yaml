# tcva tune: best of 6 evaluations (objective 217.66666666666666), LN_BOBYQA
plan:
  cem:
    init_std: 0.644047619047619
    elite_fraction: 0.01
