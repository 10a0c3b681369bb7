# Naive window policy: one fixed strategy that ignores every feedback flag.
# Turn the handle one way a fixed number of times, then pull the sash. It succeeds only when
# the seed's handle unlocks that way within the fixed count.
grasp_part()
for _ in range(3):
    rotate_part(clockwise=False)
for _ in range(8):
    pull_part()
