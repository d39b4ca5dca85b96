# Fault: no keys at all.
# expect: {scene}: the scene is empty
# nothing but comments
