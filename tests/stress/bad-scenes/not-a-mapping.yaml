# Fault: a list where the scene's keys belong.
# expect: {scene}:4:
# expect: a scene is a mapping of keys
- name: bad
- resolution: {spacing: 0.05}
