# Naive pen policy: a fixed number of turns one way, then pull, whatever the feedback says.
grasp_part()
for _ in range(5):
    rotate_part(clockwise=False)
for _ in range(3):
    pull_part()
