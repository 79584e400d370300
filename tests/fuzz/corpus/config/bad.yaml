sim: {max_time_s: -1}
hphs: {tau1: .nan}
