# Naive coffee machine policy: one fixed strategy that ignores every feedback flag.
# Turn the portafilter once, then push it down. It succeeds only when one turn releases
# the seed's bayonet.
grasp_part()
rotate_part(clockwise=False)
for _ in range(3):
    push_part()
