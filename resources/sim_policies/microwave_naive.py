# Naive microwave policy: one fixed strategy that ignores every feedback flag.
# Pull the door by its handle, never press the release button: it succeeds only when the
# seed's door is not locked.
grasp_part("the door handle")
for _ in range(8):
    pull_part()
