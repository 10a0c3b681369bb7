# Naive pressure-cooker policy: a fixed number of turns, then lift, whatever the feedback says.
grasp_part()
for _ in range(2):
    rotate_part(clockwise=False)
for _ in range(3):
    pull_part()
