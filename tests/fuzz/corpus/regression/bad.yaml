maze:
  hphs: {min_completion: 2}
