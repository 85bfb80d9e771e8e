gv:
  seed: -1
vio:
  max_messages: -5
