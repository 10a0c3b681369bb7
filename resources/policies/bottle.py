# Adaptive bottle opening: unscrew the cap using the skills' feedback, pull it off once it gives.
MAX_ACTIONS = 60  # hard bound on skill calls, whatever the feedback


def grasp_cap():
    # The first approach may miss the cap: up to 3 tries. Returns (grasped, actions used).
    for attempt in range(1, 4):
        if grasp_part():
            return True, attempt
        log(f"grasp attempt {attempt} failed")
    return False, 3


grasped, actions = grasp_cap()
clockwise = True      # most caps unscrew this way; switched if the first turn fails
first_turn = True
rotations = 0         # successful turns so far
failures = 0          # consecutive failed turns
opened = False
while grasped and not opened and actions < MAX_ACTIONS:
    turned = rotate_part(clockwise=clockwise)
    actions += 1
    if turned:
        rotations += 1
        failures = 0
    else:
        failures += 1
    if first_turn and not turned:
        clockwise = not clockwise
        log(f"first turn failed; switching direction (clockwise={clockwise})")
    first_turn = False
    # Pull more often the more the cap has turned; always pull once it stops turning.
    at_end = not turned and rotations > 0
    if at_end or random() < min(1.0, 0.15 * rotations):
        log(f"pulling after {rotations} rotations" + (" (cap stopped turning)" if at_end else ""))
        actions += 1
        if pull_part():
            log("the cap gives; pulling it off")
            for _ in range(3):
                pull_part()
                actions += 1
            opened = True
    if not opened and failures >= 3:
        # Repeated failures mean the grasp slipped: release and grasp again.
        log("grasp seems lost; releasing and grasping again")
        release_part()
        grasped, used = grasp_cap()
        actions += 1 + used
        failures = 0

if not grasped:
    log("could not grasp the cap; stopping")
log(f"done: opened={opened}, rotations={rotations}, actions={actions}")
