-- Explore: drive over the whole floor so that the sonars see every wall square and near, for
-- a map built from them ([mapping] in a mission). It uses the sonars, the odometry and, when
-- the mission builds a map, the way to that map's frontier (mapping.frontier()).
--
-- The robot follows what is on its right at about FOLLOW_AT from its centre, where the side
-- sonars read it square at half a metre, and goes round the corners of walls and furniture
-- alike; a gap it would have to squeeze through counts as a corner. It keeps a coarse grid in
-- the odometry's frame of where it has been (each cell it passes, and those beside it) and of
-- where the sonars heard obstacles. It leaves what it follows when it has gone right round it
-- (an island, or a bay of the room), when it has been following for a while over ground it
-- had been over before, or when it has lost the wall and only circles; it then drives the way
-- to the nearest floor the map has not seen (a frontier), and crosses on from there into the
-- unseen to follow whatever it meets next. Without a map, or with no frontier left, it turns
-- instead towards the heading with the most unvisited floor before the next obstacle its grid
-- knows, and crosses there. Too near something, or making no headway,
-- it backs out the way it came and turns to the freer side. The choices are made by a fixed
-- rule (ties by a seeded generator): the same readings, the same run.
-- Run it with keep_off and avoid_collision, tuned to step in only when something is nearer
-- than the explorer lets it come; it switches both off only while it backs out, since they
-- look ahead and would hold it against what it is backing away from.

local SPEED = 320        -- mm/s, cruising
local FOLLOW_AT = 650    -- mm from the robot's centre to the wall on its right
local LOST = 1300        -- mm: the right side sonar hears nothing nearer: the wall ended
local CORNER = 900       -- mm: something this near ahead: turn left (an inside corner)
local CELL = 400         -- mm, the grid's cell
local STALE_S = 10       -- s of following over old ground before it crosses elsewhere
local FOLLOW_MAX_S = 120 -- s of following at most before it crosses elsewhere
local SIDE_Y = 136       -- mm, the side sonars' offset from the centre line
local SIDE_DX = 226      -- mm between the front (7) and the rear (8) right side sonars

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


-- too near something: stop and back out, the way it came, until there is room on both
-- sides and ahead (the behaviours, which only look ahead and would hold it there, are
-- switched off while it reverses slowly, watching the sonars behind); then turn on the spot
-- to the freer side
local function escape()
  robot.velocity(0)
  robot.turn(0)
  wait(0.3)
  keep_off.off()
  avoid_collision.off()
  local t = robot.time()
  while robot.time() - t < 4 do
    local behind = math.min(range(9), range(10), range(11), range(12), range(13), range(14))
    local roomy = math.min(range(0), range(15)) > 450 and math.min(range(7), range(8)) > 450
      and math.min(range(1), range(2), range(3), range(4), range(5), range(6)) > 450
    if behind < 350 or (roomy and robot.time() - t > 1) then break end
    robot.velocity(-150)
    wait(0.1)
  end
  robot.velocity(0)
  keep_off.on()
  avoid_collision.on()
  local leftRoom = math.min(range(0), range(1), range(2))
  local rightRoom = math.min(range(5), range(6), range(7))
  robot.delta_heading(leftRoom > rightRoom and 70 + random(40) or -(70 + random(40)))
  wait(2.5)
end

-- ---- trips to the frontier ----
-- In a mission that builds a map ([mapping]), mapping.frontier() gives the way to the nearest
-- floor not seen yet, with room for the robot; the explorer drives it, replanned every
-- TRIP_REPLAN_S, and then crosses on into the unseen. Without it, it crosses by its own grid.
local TRIP_REPLAN_S = 2   -- s between two plans of the way
local TRIP_MAX_S = 300    -- s on one trip at most (its frontier moves on as the map grows)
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
local function startTrip(now)
  local way = frontierWay()
  if not way then return false end
  mode = "goto"
  trip = {way = way, since = now, planned = now}
  return true
end
local follow = {}  -- since, turned (deg, anticlockwise), lastHeading, staleSince
local function startFollow(now, h)
  mode = "follow"
  follow = {since = now, turned = 0, last = h, stale = nil}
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

  local squeezed = math.min(left, range(15)) < 380 and math.min(side, rear) < 380
  -- (a trip's way keeps its distance: nearer things are let come closer on one)
  if nearest < (mode == "goto" and 250 or 330) or robot.bumped() or squeezed then
    local onTrip = mode == "goto"
    escape()
    mode = "cross"
    if onTrip then startTrip(robot.time()) end  -- on with it from where it backed out to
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
    local v, w  -- mm/s, deg/s (anticlockwise)
    local leftNear = left < 420 or diagLeft2 < 480 or diagLeft < 540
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
      local want = clamp((FOLLOW_AT - dist) * 0.08, -25, 25)
      v = dist < FOLLOW_AT - 200 and SPEED * 0.6 or SPEED
      follow.lostSince = nil
      w = clamp(1.5 * (want - psi), -35, 35)
    end
    robot.velocity(v)
    robot.turn(w)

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
    if not way or now - trip.since > TRIP_MAX_S
      or math.sqrt((last[1] - x) ^ 2 + (last[2] - y) ^ 2) < 300 then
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
      if math.abs(err) > 40 then
        robot.velocity(0)
        robot.turn(err > 0 and 45 or -45)
      else
        -- slower the nearer something is ahead: the way keeps its room on the map, and the
        -- behaviours see to what the map does not have
        local near = clamp((ahead - 300) / 600, 0.3, 1)
        robot.velocity(SPEED * near * (1 - math.abs(err) / 60))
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
