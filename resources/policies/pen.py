# Adaptive pen opening: the cap may unscrew either way before it slides off; the skills'
# feedback decides the direction, when to pull, and when to grasp again.
MAX_ACTIONS = 60


def grasp_cap():
    # Returns (grasped, actions used); the first approach may miss.
    for attempt in range(1, 4):
        if grasp_part():
            return True, attempt
        log(f"grasp attempt {attempt} failed")
    return False, 3


grasped, actions = grasp_cap()
clockwise = random() < 0.5  # nothing tells which way a pen cap turns
rotations = 0
failures = 0
opened = False
while grasped and not opened and actions < MAX_ACTIONS:
    turned = rotate_part(clockwise=clockwise)
    actions += 1
    if turned:
        rotations += 1
        failures = 0
    else:
        failures += 1
        if rotations == 0 and failures == 1:
            clockwise = not clockwise
            log(f"the cap does not turn this way; trying clockwise={clockwise}")
    # The more it has turned, the likelier the cap is loose: pull more often. A cap that turns
    # neither way may be a push-fit one: pull it.
    stuck = not turned and (rotations > 0 or failures == 2)
    if stuck or random() < min(1.0, 0.2 * rotations):
        actions += 1
        if pull_part():
            log(f"the cap slides after {rotations} turns; pulling it off")
            for _ in range(3):
                pull_part()
                actions += 1
            opened = True
    if not opened and failures >= 3:
        log("nothing moves: the grasp is probably lost; grasping again")
        release_part()
        grasped, used = grasp_cap()
        actions += 1 + used
        failures = 0

log(f"done: opened={opened}, rotations={rotations}, actions={actions}")
