print("one")
local x = nil
print(x.field)  -- line 3: indexing nil
