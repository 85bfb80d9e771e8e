ft:
  levels: three
  gyro_prediction: maybe
vio:
  init: [a, b]
