side_m: 0.2
q7_sample: 10
