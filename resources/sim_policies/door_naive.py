# Naive door policy: one fixed strategy that ignores every feedback flag.
# Turn the handle one way a fixed number of times, then pull. It succeeds only when the
# seed's handle frees the latch that way within the fixed count.
grasp_part()
for _ in range(3):
    rotate_part(clockwise=False)
for _ in range(8):
    pull_part()
