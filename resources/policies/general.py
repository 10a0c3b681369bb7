# General adaptive policy for an object whose mechanism is unknown: the part may open by a plain
# pull, push, lift or slide, may have to be turned first (either way, by an unknown amount), or
# may be held by a lock that another part releases (a button pressed, a lever or dial turned).
# Every step is decided by the skills' feedback. The reasoner writes the scene block below for
# the object in front of the robot; the part's kind decides which strategy is tried first, and
# the goal whether the part is to open ("open") or the turn itself is asked for ("turn").
# --- scene: written for the object in front of the robot ---
PART = "the handle"
KIND = "handle"
GOAL = "open"
OTHER_PARTS = []
# --- end of scene ---

MAX_ACTIONS = 110
OPEN_STEPS = 16  # a part that keeps giving is followed this many steps: a wide door's arc is long
REGRASP_BEFORE = 10  # a handle that stops giving before this many steps is grasped afresh
spent = [0]  # skill calls so far (a list, so that functions can count into it)


def call(ok):
    spent[0] = spent[0] + 1
    return ok


def budget_left():
    return spent[0] < MAX_ACTIONS


def grasp(part, tries):
    for attempt in range(1, tries + 1):
        if call(grasp_part(part)):
            return True
        log(f"grasp attempt {attempt} on {part} failed")
    return False


def motion(way):
    # 0: pull (also a lift from above), 1 and 2: sideways (a swing or a slide), 3: push.
    if way == 0:
        return call(pull_part())
    if way == 3:
        return call(push_part())
    return call(move_part(positive=(way == 1)))


def keep_moving(way, steps):
    # Keeps the motion that moves; switches after a miss; stops after a miss of every motion.
    moved = 0
    misses = 0
    while moved < steps and misses < 3 and budget_left():
        if motion(way):
            moved += 1
            misses = 0
        else:
            misses += 1
            way = (way + 1) % 3  # a push, once the part has given, would close it again
    return moved


def probe(with_push):
    # One step of each motion until one gives; the way that moved, or -1.
    ways = [0, 1, 2]
    if with_push:
        ways = ways + [3]
    for way in ways:
        if budget_left() and motion(way):
            return way
    return -1


def open_from(way):
    moved = 1 + keep_moving(way, OPEN_STEPS - 1)
    log(f"the part gives ({['pull', 'move +', 'move -', 'push'][way]}): moved {moved} steps")
    # A handle that moved and then stops may have carried the hand out of its reach (a door's
    # arc turns the hand) or slipped in the fingers: let go, grasp it afresh where it is now and
    # go on, twice at most. Only a handle: a lid or a cap let go in the air falls back. A hand
    # that cannot back off from it stays: grasping again from there would push the part back.
    regrasps = 0
    while KIND == "handle" and moved < REGRASP_BEFORE and regrasps < 2 and budget_left():
        regrasps += 1
        if not call(release_part()):
            log("the hand cannot back off from the part; it stays")
            break
        if not grasp(PART, 1):
            break
        more = keep_moving(way, OPEN_STEPS - moved)
        log(f"grasped afresh: moved {more} more steps")
        if more == 0:
            break
        moved += more
    return moved


def turn_then_open():
    # Turn either way, a cap first the way a right-hand thread unscrews (counter-clockwise as
    # the hand sees it); after each turn, try the plain motions more often the more it has
    # turned, and always once it stops turning after having turned.
    clockwise = False if KIND == "cap" else random() < 0.5
    rotations = 0
    failures = 0
    regrasps = 0
    while rotations < 24 and failures < 3 and budget_left():
        turned = call(rotate_part(clockwise=clockwise))
        if turned:
            rotations += 1
            failures = 0
        else:
            failures += 1
            if rotations == 0 and failures == 1:
                clockwise = not clockwise
                log(f"it does not turn; trying clockwise={clockwise}")
        if (not turned and rotations > 0) or random() < min(1.0, 0.3 * rotations):
            way = probe(False)
            if way >= 0:
                log(f"after {rotations} turns the part gives")
                moved = open_from(way)
                if moved < 5 and rotations > 0:
                    # Held turned, the wrist may lack the roll to follow: turn back, go on.
                    back = 0
                    while back < rotations and budget_left() and call(rotate_part(clockwise=not clockwise)):
                        back += 1
                    moved += keep_moving(way, 6)
                return moved
            if not turned:
                # The wrist may have run out of turn, or the part slipped in the fingers: take it
                # afresh (the hand unwound) and turn on the same way, twice at most.
                if regrasps < 2 and call(release_part()) and grasp(PART, 1):
                    regrasps += 1
                    failures = 0
                    log(f"it stopped after {rotations} turns and does not give: grasped afresh to turn on")
                    continue
                log(f"it stopped after {rotations} turns and does not give")
                return 0
    if rotations == 0 and budget_left():
        # It turns neither way: still held, it may come off by a plain motion (a lid lifted by
        # its knob), which a grasp afresh might not find again.
        way = probe(False)
        if way >= 0:
            log("it does not turn, but gives")
            return open_from(way)
    log(f"turning gave nothing ({rotations} turns)")
    return 0


def try_target(first):
    # Grasp the part and try what its kind suggests first; the steps it moved.
    if not (grasp(None if first else PART, 3)):
        return 0
    turn_first = KIND == "cap" or KIND == "lid" or KIND == "knob"
    moved = 0
    if not turn_first:
        way = probe(True)
        if way >= 0:
            return open_from(way)
    moved = turn_then_open()
    if moved == 0 and turn_first and budget_left():
        call(release_part())
        if grasp(PART, 2):
            way = probe(True)
            if way >= 0:
                moved = open_from(way)
    if moved == 0:
        call(release_part())
    return moved


def press(part):
    # A button: reach it with the gripper closed and push; True when it gave.
    for attempt in range(1, 3):
        if call(touch_part(part)):
            pressed = call(push_part())
            call(release_part())
            return pressed
        log(f"touch attempt {attempt} on {part} failed")
    return False


def turn_fully(part):
    # A lever or a dial: turn it to its stop one way, else the other; the steps it turned.
    if not grasp(part, 2):
        return 0
    clockwise = random() < 0.5
    turns = 0
    for side in range(2):
        while turns < 12 and budget_left() and call(rotate_part(clockwise=clockwise)):
            turns += 1
        if turns > 0:
            break
        clockwise = not clockwise
    if turns == 0:
        way = probe(True)  # a lever that slides or is pulled
        if way >= 0:
            turns = 1 + keep_moving(way, 2)
    call(release_part())
    log(f"{part}: {turns} steps")
    return turns


def operate_target():
    # The part itself is a button or a switch: press it, else turn or slide it.
    if press(None):
        log("pressed")
        return 1
    return turn_fully(PART)


def turn_to_stop():
    # The turn is the goal (a faucet's lever, a dial): turn the part one way until it stops,
    # else the other way, grasped afresh when a turn stops (the wrist may have run out of roll),
    # twice at most, and leave it turned: turning back, or trying to open it, would undo it.
    if not grasp(None, 3):
        return 0
    clockwise = False if KIND == "cap" else random() < 0.5
    turns = 0
    regrasps = 0
    for side in range(2):
        while turns < 24 and budget_left():
            if call(rotate_part(clockwise=clockwise)):
                turns += 1
                continue
            if turns == 0 or regrasps >= 2 or not call(release_part()) or not grasp(PART, 1):
                break
            regrasps += 1
            log(f"it stopped after {turns} turns: grasped afresh to turn on")
            if not call(rotate_part(clockwise=clockwise)):
                break
            turns += 1
        if turns > 0:
            break
        clockwise = not clockwise
        log(f"it does not turn; trying clockwise={clockwise}")
    call(release_part())
    log(f"turned {turns} steps")
    return turns


if KIND == "button" or KIND == "switch":
    moved = operate_target()
elif GOAL == "turn" and budget_left() and turn_to_stop() > 0:
    moved = 1
else:
    moved = try_target(True)
    for other in OTHER_PARTS:
        if moved > 0 or not budget_left():
            break
        log(f"the part does not move: it may be locked; trying {other[0]}")
        if other[1] == "button" or other[1] == "switch":
            # A button's travel may be shorter than a step: a push reported as blocked may still
            # have released the lock, so the part is tried again either way before turning it.
            press(other[0])
            moved = try_target(False)
            if moved == 0 and budget_left() and turn_fully(other[0]) > 0:
                moved = try_target(False)
        elif turn_fully(other[0]) > 0:
            moved = try_target(False)
    if moved == 0 and budget_left() and len(OTHER_PARTS) == 0:
        log("nothing gave; one more try from a fresh grasp")
        moved = try_target(False)
log(f"done: moved {moved} steps, {spent[0]} skill calls")
