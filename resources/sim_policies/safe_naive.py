# Naive safe policy: one fixed strategy that ignores every feedback flag.
# Always turn the knob one way first, then pull the handle. It locks a safe that was open
# and opens a locked one only when the seed's knob turns that way far enough.
grasp_part("the knob")
for _ in range(4):
    rotate_part(clockwise=False)
release_part()
grasp_part("the handle")
for _ in range(8):
    pull_part()
