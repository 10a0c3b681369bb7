# Naive bottle policy: one fixed strategy that ignores every feedback flag.
# Turn the way most caps open (counter-clockwise seen from above) a fixed number of times,
# then pull. It succeeds only when the seed's cap opens that way and the fixed count suffices.
grasp_part()
for _ in range(5):
    rotate_part(clockwise=False)
for _ in range(3):
    pull_part()
