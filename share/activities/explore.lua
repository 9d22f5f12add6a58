-- Explore: wander the floor so that the sonars see every wall, for a map built from them
-- ([mapping] in a mission). The robot follows the wall on its right at about half a metre,
-- where its side sonars read it square and near; now and then it leaves the wall and crosses
-- the room, to meet what stands in the middle and follow that in turn. When something is near
-- in front it turns left; when it makes no headway it backs off and turns round. A fixed seed
-- makes every run the same. Run it with keep_off and avoid_collision.
local SPEED = 300       -- mm/s
local WALL = 500        -- mm kept from the wall on the right
local NEAR = 600        -- mm: something this near in front makes it turn left
local LOST = 1500       -- mm: no wall within this on the right: it has lost the wall
local FOLLOW_S = 40     -- s along walls before it crosses the room (and twice that at most)

local state = 12345
local function random(n)  -- 0 to n - 1
  state = (state * 1103515245 + 12345) % 2147483648
  return state % n
end

local function range(i) return robot.sonar(i) or 5000 end

local function turn(deg)
  robot.velocity(0)
  robot.delta_heading(deg)
  wait(0.4 + math.abs(deg) / 60)
end

local function stuckCheck(s)
  if robot.time() - s.t > 4 then
    local x, y = robot.pose()
    if math.sqrt((x - s.x) ^ 2 + (y - s.y) ^ 2) < 150 then
      robot.move(-300)
      wait(1.5)
      turn(90 + random(90))
    end
    s.x, s.y, s.t = x, y, robot.time()
  end
end

local stuck = {t = robot.time()}
stuck.x, stuck.y = robot.pose()
local mode, since = "cross", robot.time()
while true do
  local ahead = math.min(range(2), range(3), range(4), range(5))
  local right = math.min(range(6), range(7))
  if ahead < NEAR then
    turn(45 + random(45))                       -- left, away from it
    if mode == "cross" then mode, since = "follow", robot.time() end
  elseif mode == "cross" then
    robot.velocity(SPEED)
    robot.turn(0)
  else
    -- along the wall on the right: steer to keep WALL from it
    local err = math.max(-400, math.min(400, right - WALL))
    robot.velocity(right < LOST and SPEED or SPEED / 2)
    robot.turn(right < LOST and -err / 20 or -25)  -- lost: curve right to find it again
    if robot.time() - since > FOLLOW_S + random(FOLLOW_S) then
      turn(60 + random(120))                    -- away from the wall, then across
      mode, since = "cross", robot.time()
    end
  end
  stuckCheck(stuck)
  wait(0.1)
end
