-- Explore: drive over the whole floor so that the sonars see every wall square and near, for
-- a map built from them ([mapping] in a mission). It uses the sonars, the odometry and, when
-- the mission builds a map, the way to that map's frontier (mapping.frontier()).
--
-- The robot follows what it meets at about FOLLOW_AT from its centre, where the side sonars
-- read it square at half a metre, on its right one time and on its left the next (one hand
-- only leads round every corner the same way, past the same openings). It goes round the
-- corners of walls and furniture alike, keeps to the middle of a passage narrower than twice
-- FOLLOW_AT, and takes a gap it would have to squeeze through for a corner. It keeps a coarse
-- grid in the odometry's frame of where it has been (each cell it passes, and those beside
-- it) and of where the sonars heard obstacles. It leaves what it follows when it has gone
-- right round it (an island, or a bay of the room), when it has been following for a while
-- over ground it had been over before, or when it has lost the wall and only circles; it then
-- drives the way to the nearest floor the map has not seen (a frontier), and crosses on from
-- there into the unseen to follow whatever it meets next. A frontier it went for twice and
-- still found there (a passage the map leaves open that the robot cannot pass, a nook too
-- narrow to see into), or could not reach in a minute, it gives up on (mapping.give_up).
-- Without a map, or with no frontier left, it turns instead towards the heading with the most
-- unvisited floor before the next obstacle its grid knows, and crosses there. Too near
-- something, or making no headway, it backs out the way it came (or goes forward, its back
-- against something) and turns to the side with room for its front and back to swing;
-- wedged where it last escaped, it moves longer and turns the other way. With room round it
-- to turn on the spot (nothing nearer its centre than SPIN_ROOM), it turns there instead of
-- backing out while it follows or crosses. Where it had to back out TRAP_ESCAPES times
-- within TRAP_RADIUS in TRAP_WINDOW_S (a bay, a slot or a gap it cannot turn in), it gives up
-- the frontier there, stops following on near it and goes elsewhere. The choices are made by
-- a fixed rule (ties by a seeded generator): the same readings, the same run.
-- Run it with keep_off and avoid_collision, tuned to step in only when something is nearer
-- than the explorer lets it come; it switches both off only while it backs out, since they
-- look ahead and would hold it against what it is backing away from.

local SPEED = 320        -- mm/s, cruising
local FOLLOW_AT = 650    -- mm from the robot's centre to the wall it follows
local LOST = 1300        -- mm: the side sonar hears nothing nearer: the wall ended
local CORNER = 900       -- mm: something this near ahead: turn left (an inside corner)
local CELL = 400         -- mm, the grid's cell
local STALE_S = 10       -- s of following over old ground before it crosses elsewhere
local FOLLOW_MAX_S = 120 -- s of following at most before it crosses elsewhere
local SIDE_Y = 136       -- mm, the side sonars' offset from the centre line
local SIDE_DX = 226      -- mm between the front (7, 0) and the rear (8, 15) side sonars
local LEFT_NEAR = 300    -- mm: the left side sonar reads this near: turn away (the body's edge
                         -- is then 250 mm from it)
local SQUEEZE = 260      -- mm: both sides this near: too narrow a way to go on in
local SPIN_ROOM = 380    -- mm: nothing nearer its centre than this: room to turn on the spot
                         -- (the body's rear corners are 326 mm from it)

-- a seeded generator (Lua's math.random is not seeded the same from run to run)
local state = 12345
local function random(n)  -- 0 to n - 1
  state = (state * 1103515245 + 12345) % 2147483648
  return state % n
end

local function clamp(v, lo, hi) return math.max(lo, math.min(hi, v)) end
local function wrap(deg) return (deg + 180) % 360 - 180 end
local function range(i) return robot.sonar(i) or 5000 end

-- the sonars' headings on the robot (deg) and positions (mm), for placing their echoes
local BEARING = {90, 50, 30, 10, -10, -30, -50, -90, -90, -130, -150, -170, 170, 150, 130, 90}
local SX = {69, 114, 148, 166, 166, 148, 114, 69, -157, -203, -237, -255, -255, -237, -203, -157}
local SY = {136, 119, 78, 27, -27, -78, -119, -136, -136, -119, -78, -27, 27, 78, 119, 136}

-- mm from the robot's centre to the nearest echo any sonar hears
local function spinRoom()
  local room = 5000
  for i = 0, 15 do
    local r = robot.sonar(i)
    if r then
      local b = math.rad(BEARING[i + 1])
      local ex, ey = SX[i + 1] + r * math.cos(b), SY[i + 1] + r * math.sin(b)
      room = math.min(room, math.sqrt(ex * ex + ey * ey))
    end
  end
  return room
end

-- the grid: visited[key] = time first passed near; hits[key] = echoes heard there
local visited, hits = {}, {}
local function key(i, j) return i * 4096 + j end
local function cellOf(x, y) return math.floor(x / CELL), math.floor(y / CELL) end

local function markVisit(x, y, now)
  local ci, cj = cellOf(x, y)
  for di = -1, 1 do
    for dj = -1, 1 do
      local k = key(ci + di, cj + dj)
      if not visited[k] then visited[k] = now end
    end
  end
end

local function markEchoes(x, y, h)
  for i = 0, 15 do
    local r = robot.sonar(i)
    if r and r < 2500 then
      local a = math.rad(h)
      local sx = x + SX[i + 1] * math.cos(a) - SY[i + 1] * math.sin(a)
      local sy = y + SX[i + 1] * math.sin(a) + SY[i + 1] * math.cos(a)
      local b = a + math.rad(BEARING[i + 1])
      local k = key(cellOf(sx + r * math.cos(b), sy + r * math.sin(b)))
      hits[k] = (hits[k] or 0) + 1
    end
  end
end

local function blocked(i, j) return (hits[key(i, j)] or 0) >= 10 end

-- how much unvisited floor lies along a heading before the first known obstacle
local function promise(x, y, heading)
  local a = math.rad(heading)
  local score, free = 0, 0
  for d = 300, 5000, 200 do
    local i, j = cellOf(x + d * math.cos(a), y + d * math.sin(a))
    if blocked(i, j) then break end
    free = d
    if not visited[key(i, j)] then score = score + 1 end
  end
  if free < 900 then return -1 end
  return score
end

-- the heading (odometry frame, deg) to cross towards
local function chooseHeading(x, y, h)
  local best, bestScore = nil, -1
  local offset = random(30)
  for k = 0, 11 do
    local heading = wrap(offset + 30 * k)
    local s = promise(x, y, heading)
    -- a little in favour of going on rather than back where it came from
    s = s + (1 - math.abs(wrap(heading - h)) / 180) * 0.5
    if s > bestScore then best, bestScore = heading, s end
  end
  if not best or bestScore < 1 then
    best = wrap(h + 90 + random(180))  -- nothing promising: anywhere away from the wall
  end
  return best
end

local function turnTo(heading)
  robot.velocity(0)
  robot.heading(heading)
  local t = robot.time()
  repeat
    wait(0.1)
    local _, _, h = robot.pose()
  until math.abs(wrap(heading - h)) < 4 or robot.time() - t > 6
end


-- where it keeps having to back out: TRAP_ESCAPES times within TRAP_RADIUS in TRAP_WINDOW_S
local TRAP_ESCAPES, TRAP_RADIUS, TRAP_WINDOW_S = 3, 1200, 60
local escapes, traps = {}, {}  -- {x, y, time} of each escape; {x, y} of each trap
local function nearTrap(x, y)
  for _, t in ipairs(traps) do
    if math.sqrt((t[1] - x) ^ 2 + (t[2] - y) ^ 2) < TRAP_RADIUS then return true end
  end
  return false
end
local function noteEscape(x, y, now)
  local recent = {{x, y, now}}  -- (older ones are dropped: the list stays short however long
  for _, e in ipairs(escapes) do  -- the mission)
    if now - e[3] < TRAP_WINDOW_S then recent[#recent + 1] = e end
  end
  escapes = recent
  local n, sx, sy = 0, 0, 0
  for _, e in ipairs(escapes) do
    if math.sqrt((e[1] - x) ^ 2 + (e[2] - y) ^ 2) < TRAP_RADIUS then
      n, sx, sy = n + 1, sx + e[1], sy + e[2]
    end
  end
  if n >= TRAP_ESCAPES and not nearTrap(x, y) then
    traps[#traps + 1] = {sx / n, sy / n}
    -- (the frontier there is not offered again)
    if mapping and mapping.give_up then mapping.give_up(sx / n, sy / n) end
  end
end

-- too near something: stop and back out, the way it came, until there is room on both
-- sides and ahead (the behaviours, which only look ahead and would hold it there, are
-- switched off while it reverses slowly, watching the sonars behind); then turn on the spot
-- to the freer side. With its back against something (the rear bumper), or when backing out
-- from here did not get it out the last time and there is more room ahead, it goes forward
-- instead. Escaping again where it last escaped (wedged in, or turning back into the same
-- corner), it moves longer and turns the other way from the last time.
local lastEscape = {again = 0}
local function escape()
  local ex, ey = robot.pose()
  local now = robot.time()
  noteEscape(ex, ey, now)
  if lastEscape.t and now - lastEscape.t < 20
    and math.sqrt((ex - lastEscape.x) ^ 2 + (ey - lastEscape.y) ^ 2) < 250 then
    lastEscape.again = lastEscape.again + 1
  else
    lastEscape.again = 0
  end
  lastEscape.x, lastEscape.y, lastEscape.t = ex, ey, now
  local _, frontHit, rearHit = robot.bumped()
  robot.velocity(0)
  robot.turn(0)
  wait(0.3)
  keep_off.off()
  avoid_collision.off()
  -- straight ahead or behind (within 30 degrees of it), and the corners (at 50 and 130
  -- degrees), which in a narrow way read its sides
  local function before() return math.min(range(2), range(3), range(4), range(5)) end
  local function behind() return math.min(range(10), range(11), range(12), range(13)) end
  local forward = not frontHit
    and (rearHit or (lastEscape.again % 2 == 1 and before() > behind()))
  local t = robot.time()
  local longest = math.min(4 + 2 * lastEscape.again, 10)
  while robot.time() - t < longest do
    local roomy = math.min(range(0), range(15)) > 450 and math.min(range(7), range(8)) > 450
      and math.min(range(1), range(2), range(3), range(4), range(5), range(6)) > 450
    local blocked
    if forward then
      blocked = before() < 350 or math.min(range(1), range(6)) < 200
    else
      blocked = behind() < 350 or math.min(range(9), range(14)) < 250
    end
    if blocked or (roomy and robot.time() - t > 1 + lastEscape.again) then break end
    robot.velocity(forward and 150 or -150)
    wait(0.1)
  end
  robot.velocity(0)
  keep_off.on()
  avoid_collision.on()
  -- turning left on the spot swings its front to the left and its back to the right (with
  -- something near, avoid_collision, back on, has its say in the turn too: turning with it
  -- off for the turn got round less of the office)
  local leftRoom = math.min(range(0), range(1), range(2), range(8), range(9))
  local rightRoom = math.min(range(5), range(6), range(7), range(14), range(15))
  local toLeft = leftRoom > rightRoom
  if lastEscape.again > 0 then
    toLeft = not lastEscape.toLeft
  end
  lastEscape.toLeft = toLeft
  robot.delta_heading(toLeft and 70 + random(40) or -(70 + random(40)))
  wait(2.5)
end

-- ---- trips to the frontier ----
-- In a mission that builds a map ([mapping]), mapping.frontier() gives the way to the nearest
-- floor not seen yet, with room for the robot; the explorer drives it, replanned every
-- TRIP_REPLAN_S, and then crosses on into the unseen. Without it, it crosses by its own grid.
local TRIP_REPLAN_S = 2   -- s between two plans of the way
local TRIP_MAX_S = 60     -- s on the way to one frontier at most before it gives up on it
local TRIP_TRIES = 2      -- times it goes for one frontier (and backs out, or gets there and
                          -- it is still there) before it gives up on it
local LOOKAHEAD = 500     -- mm along the way

-- (heading_for: the end of the way it is on, kept to while that frontier lasts)
local function frontierWay(heading_for)
  if not (mapping and mapping.frontier) then return nil end
  local xy
  if heading_for then
    xy = {mapping.frontier(heading_for[1], heading_for[2])}
  else
    xy = {mapping.frontier()}
  end
  if #xy < 4 then return nil end
  local way = {}
  for k = 1, #xy - 1, 2 do way[#way + 1] = {xy[k], xy[k + 1]} end
  return way
end

-- the point of the way to steer for: the first LOOKAHEAD or more from the robot, else its end
local function steerPoint(way, x, y)
  for _, p in ipairs(way) do
    if math.sqrt((p[1] - x) ^ 2 + (p[2] - y) ^ 2) >= LOOKAHEAD then return p end
  end
  return way[#way]
end

-- ---- the main loop ----
local mode = "follow"
local trip = {}  -- way, since, planned
-- the frontiers it went for and did not see past: {x, y, times}, counted each time it backs
-- out on the way to one and each time it gets there. One it has gone for TRIP_TRIES times
-- (the frontier still there), or not reached in TRIP_MAX_S, it gives up on (mapping.give_up:
-- a passage the map leaves open that the robot cannot pass, a nook too narrow to see into)
local tried = {}
local function giveUp(goal)
  if mapping and mapping.give_up then mapping.give_up(goal[1], goal[2]) end
end
local function triedFor(goal)
  local entry
  for _, b in ipairs(tried) do
    if math.sqrt((b[1] - goal[1]) ^ 2 + (b[2] - goal[2]) ^ 2) < 800 then
      entry = b
      break
    end
  end
  if not entry then
    entry = {goal[1], goal[2], 0}
    tried[#tried + 1] = entry
  end
  entry[3] = entry[3] + 1
  if entry[3] >= TRIP_TRIES then giveUp(goal) end
end
local function startTrip(now)
  local way = frontierWay()
  if not way then return false end
  mode = "goto"
  trip = {way = way, since = now, planned = now}
  return true
end
-- what it follows is on its right one time and on its left the next: a wall followed on
-- one hand only leads round the same way at every corner, and past the same openings
local follow = {hand = 1}   -- hand (1: right, -1: left), since, turned (deg, anticlockwise),
                            -- last (heading), stale (since when on old ground)
local function startFollow(now, h)
  mode = "follow"
  follow = {hand = -follow.hand, since = now, turned = 0, last = h, stale = nil}
end
-- sonar i as seen following on the right: on the left, its mirror image across the robot's
-- axis (0..7 the front ring from the left, 8..15 the rear from the right)
local function heard(i)
  if follow.hand > 0 then return range(i) end
  return range(i < 8 and 7 - i or 23 - i)
end
local stuck = {t = robot.time()}
stuck.x, stuck.y, stuck.h = robot.pose()

local x0, y0, h0 = robot.pose()
startFollow(robot.time(), h0)
mode = "cross"  -- first head off straight to meet a wall

while true do
  local now = robot.time()
  local x, y, h = robot.pose()
  markVisit(x, y, now)
  markEchoes(x, y, h)

  local ahead = math.min(range(3), range(4))
  local diagRight, diagLeft = range(5), range(2)
  local side, rear = range(7), range(8)

  local left, diagLeft2 = range(0), range(1)
  local diagRight2 = range(6)
  local nearest = math.min(range(1), range(2), range(3), range(4), range(5), range(6))

  local squeezed = math.min(left, range(15)) < SQUEEZE and math.min(side, rear) < SQUEEZE
  -- (a trip's way keeps its distance: nearer things are let come closer on one)
  local tooNear = nearest < (mode == "goto" and 250 or 330)
  -- following or crossing, with room round it, it turns on the spot rather than back out
  -- (on a trip the way leads on into what is near: it backs out)
  local spinOnly = tooNear and mode ~= "goto" and not robot.bumped() and not squeezed
    and spinRoom() > SPIN_ROOM
  if spinOnly then
    if mode == "cross" then startFollow(now, h) end
  elseif tooNear or robot.bumped() or squeezed then
    local onTrip = mode == "goto"
    escape()
    mode = "cross"
    if onTrip then
      if trip.way then triedFor(trip.way[#trip.way]) end
      startTrip(robot.time())  -- on with it from where it backed out to, or to another
    end
  elseif mode == "cross" then
    if ahead < CORNER or diagRight < 0.8 * CORNER or diagLeft < 0.8 * CORNER then
      startFollow(now, h)
    else
      -- straight on, edging away from anything close beside
      local push = 0
      if left < 500 then push = push - (500 - left) * 0.1 end
      if side < 500 then push = push + (500 - side) * 0.1 end
      robot.velocity(SPEED)
      robot.turn(clamp(push, -30, 30))
    end
  end

  if mode == "follow" then
    -- (written for the right hand: on the left, the sonars mirrored and the turns reversed)
    local diagRight, diagLeft = heard(5), heard(2)
    local side, rear = heard(7), heard(8)
    local left, diagLeft2 = heard(0), heard(1)
    local diagRight2 = heard(6)
    local v, w  -- mm/s, deg/s (anticlockwise)
    local leftNear = left < LEFT_NEAR or diagLeft2 < 480 or diagLeft < 540
    if ahead < CORNER or diagRight < 0.7 * CORNER or diagRight2 < 480 or leftNear then
      -- something ahead (or near on the front left, where a face parallel to the way it goes
      -- gives the front sonars no echo: too narrow a way): turn left, slowing the nearer it
      -- is, on the spot when it is near or on the left
      v = (leftNear or ahead < 550) and 0 or clamp((ahead - 450) * 0.6, 60, SPEED * 0.6)
      w = 45
    elseif side > LOST then
      -- the wall on the right ended (a corner round to the right): arc round it
      v = SPEED * 0.7
      w = -math.deg(v / FOLLOW_AT)
      follow.lostSince = follow.lostSince or now
    else
      -- keep FOLLOW_AT from it and parallel to it
      local psi = 0  -- deg, pointing away from the wall
      if rear < LOST then psi = math.deg(math.atan(side - rear, SIDE_DX)) end
      local dist = math.min(side, rear < LOST and rear or side) + SIDE_Y
      -- between two things less than twice FOLLOW_AT apart (a passage): keep to its middle
      local target = FOLLOW_AT
      if left < 2 * FOLLOW_AT then
        target = math.min(FOLLOW_AT, (side + left) / 2 + SIDE_Y)
      end
      local want = clamp((target - dist) * 0.08, -25, 25)
      v = dist < FOLLOW_AT - 200 and SPEED * 0.6 or SPEED
      follow.lostSince = nil
      w = clamp(1.5 * (want - psi), -35, 35)
    end
    if spinOnly then  -- too near to go on: turn away on the spot
      v = 0
      w = math.max(w, 45)
    end
    robot.velocity(v)
    robot.turn(follow.hand * w)

    -- how far round it has gone, and whether this is new ground
    follow.turned = follow.turned + wrap(h - follow.last)
    follow.last = h
    local first = visited[key(cellOf(x, y))]
    if first and first < now - 20 then
      follow.stale = follow.stale or now
    else
      follow.stale = nil
    end
    local leave = math.abs(follow.turned) > 340                 -- right round (an island, a bay)
      or (nearTrap(x, y) and now - follow.since > 3)            -- where it keeps backing out
      or (follow.stale and now - follow.stale > STALE_S)        -- old ground
      or now - follow.since > FOLLOW_MAX_S
      or (follow.lostSince and now - follow.lostSince > 8)    -- circling in the open
    if leave and ahead > CORNER and not startTrip(now) then
      turnTo(chooseHeading(x, y, h))
      mode = "cross"
    end
  end

  if mode == "goto" then
    if now - trip.planned > TRIP_REPLAN_S then
      trip.way = frontierWay(trip.way and trip.way[#trip.way])
      trip.planned = now
    end
    local way = trip.way
    local last = way and way[#way]
    local late = way and now - trip.since > TRIP_MAX_S
    if late then giveUp(last) end
    local there = way and math.sqrt((last[1] - x) ^ 2 + (last[2] - y) ^ 2) < 300
    if there then triedFor(last) end
    if not way or late or there then
      -- there, or nowhere left to go: cross on, into the unseen beyond the frontier
      local heading = chooseHeading(x, y, h)
      if way and #way >= 2 then
        local a, b = way[#way - 1], way[#way]
        heading = math.deg(math.atan(b[2] - a[2], b[1] - a[1]))
      end
      turnTo(heading)
      mode = "cross"
    else
      local p = steerPoint(way, x, y)
      local err = wrap(math.deg(math.atan(p[2] - y, p[1] - x)) - h)
      -- (on the spot only for a sharp bend: the way bends round what it passes, and turning
      -- on the spot for bends over 40 degrees took a fifth of its trips)
      if math.abs(err) > 70 then
        robot.velocity(0)
        robot.turn(err > 0 and 45 or -45)
      else
        -- slower the nearer something is ahead: the way keeps its room on the map, and the
        -- behaviours see to what the map does not have
        local near = clamp((ahead - 300) / 400, 0.35, 1)
        robot.velocity(SPEED * near * (1 - math.abs(err) / 100))
        robot.turn(clamp(1.5 * err, -45, 45))
      end
    end
  end

  -- no headway (neither moved nor turned for a while): back off and turn away
  if now - stuck.t > 4 then
    if math.sqrt((x - stuck.x) ^ 2 + (y - stuck.y) ^ 2) < 150 and math.abs(wrap(h - stuck.h)) < 30 then
      escape()
      mode = "cross"
    end
    stuck.x, stuck.y, stuck.h = robot.pose()
    stuck.t = robot.time()
  end
  wait(0.1)
end
