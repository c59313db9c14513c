"""The Lua scripts a :class:`RedisStore` runs in Redis: each one step, atomically.

Keys of a namespace ``triune:<ns>``: ``memory:<name>`` (a hash: version, info, evaluation,
node, token), ``nodes`` (the node counter), ``epoch`` (counts the drops), ``names:shared``
and ``names:local`` (the names some node shares, or keeps in its process). Channels: ``states``
(each message the new states a script made, in order), ``sync:<node>`` and ``control``.

The epoch tells the two ways the memories can vanish apart: ``drop()`` raises it, so a
node whose epoch is lower starts again from version 0; a Redis restart without persistence
loses it with everything else, so a node finding no epoch (or a lower one) knows the data
was lost and puts its own state back. Every script that writes checks it first.
"""

from __future__ import annotations

from typing import Any

# A node joins: its number, and the epoch (set to 1 in a namespace that has none).
JOIN = """
local node = redis.call('INCR', KEYS[1])
if redis.call('EXISTS', KEYS[2]) == 0 then redis.call('SET', KEYS[2], 1) end
return {node, tonumber(redis.call('GET', KEYS[2]))}
"""

# After a restart that lost the counter, numbers below a running node's must not be given
# again (the new node would take the running one's writes for its own).
FLOOR = """
if tonumber(redis.call('GET', KEYS[1]) or '0') < tonumber(ARGV[1]) then
  redis.call('SET', KEYS[1], ARGV[1])
end
return 1
"""

# Creating adopts the shared state when another node created the memory first; creating is not
# a write, so the version stays whatever it is. KEYS: hash, shared names, local names, epoch.
# ARGV: info, evaluation, name, epoch.
CREATE = """
if redis.call('SISMEMBER', KEYS[3], ARGV[3]) == 1 then return {'local'} end
local epoch = tonumber(redis.call('GET', KEYS[4]) or '0')
if epoch > tonumber(ARGV[4]) then return {'dropped', epoch} end
if epoch < tonumber(ARGV[4]) then redis.call('SET', KEYS[4], ARGV[4]) end
redis.call('SADD', KEYS[2], ARGV[3])
if redis.call('EXISTS', KEYS[1]) == 0 then
  redis.call('HSET', KEYS[1], 'version', 0, 'info', ARGV[1], 'evaluation', ARGV[2], 'node', 0)
end
local state = redis.call('HMGET', KEYS[1], 'version', 'info', 'evaluation')
return {'ok', state[1], state[2], state[3]}
"""

# A memory kept in one node's process: refused if another node shares the name.
# KEYS: shared names, local names. ARGV: name.
CLAIM_LOCAL = """
if redis.call('SISMEMBER', KEYS[1], ARGV[1]) == 1 then return 0 end
redis.call('SADD', KEYS[2], ARGV[1])
return 1
"""

# A batch of writes, one after another: the version counts the writes of every node, and one
# message carries the new state of every write of the batch, so that a node applies them
# without asking Redis again. A write never goes below the writer's own version: when Redis
# holds less (its data was lost), the writer is told so and puts its state back first; the
# writes before it stand, the ones from it on are not made. KEYS: epoch, the writer's states
# channel, then the hash of each write's memory. ARGV: node, epoch, and the writes as a JSON
# list, each [name, info or false, evaluation or false, the writer's version, token] (one
# argument rather than seven a write: the client encodes each argument on its own). Returns
# {'ok', then version, info, evaluation per write}, or {'behind', k, then those of the writes
# before the k-th}, or {'dropped', epoch}, or {'lost'}. The message: {node, 0, then name,
# version, info, evaluation per write made}.
WRITE = """
local epoch = tonumber(redis.call('GET', KEYS[1]) or '0')
if epoch > tonumber(ARGV[2]) then return {'dropped', epoch} end
if epoch < tonumber(ARGV[2]) then return {'lost'} end
local writes = cjson.decode(ARGV[3])
local reply, message = {'ok'}, {tonumber(ARGV[1]), 0}
for i, w in ipairs(writes) do
  local key = KEYS[i + 2]
  local held = redis.call('HMGET', key, 'version', 'info', 'evaluation')
  if (not held[1]) or tonumber(held[1]) < w[4] then
    reply[1] = 'behind'
    table.insert(reply, 2, i)
    break
  end
  local version = tonumber(held[1]) + 1
  local info, evaluation = w[2] or held[2], w[3] or held[3]
  redis.call('HSET', key, 'version', version, 'info', info, 'evaluation', evaluation,
             'node', ARGV[1], 'token', w[5])
  table.insert(reply, version)
  table.insert(reply, info)
  table.insert(reply, evaluation)
  table.insert(message, w[1])
  table.insert(message, version)
  table.insert(message, info)
  table.insert(message, evaluation)
end
if #message > 2 then redis.call('PUBLISH', KEYS[2], cjson.encode(message)) end
return reply
"""

# A node puts its state of a memory back (after a reconnection, or finding data lost): the
# highest version wins, a tie goes to the lower node number. Returns what Redis holds then.
# KEYS: hash, the states channel, epoch, shared names. ARGV: version, info, evaluation, node,
# epoch, name.
REPUBLISH = """
local epoch = tonumber(redis.call('GET', KEYS[3]) or '0')
if epoch > tonumber(ARGV[5]) then return {'dropped', epoch} end
if epoch < tonumber(ARGV[5]) then redis.call('SET', KEYS[3], ARGV[5]) end
redis.call('SADD', KEYS[4], ARGV[6])
local held = redis.call('HMGET', KEYS[1], 'version', 'node')
local version, node = tonumber(held[1] or '-1'), tonumber(held[2] or '0')
local mine, me = tonumber(ARGV[1]), tonumber(ARGV[4])
local put = 0
if version < mine or (version == mine and node ~= 0 and me < node) then
  redis.call('HSET', KEYS[1], 'version', mine, 'info', ARGV[2], 'evaluation', ARGV[3], 'node', me)
  redis.call('PUBLISH', KEYS[2], cjson.encode({me, 2, ARGV[6], mine, ARGV[2], ARGV[3]}))
  put = 1
end
local state = redis.call('HMGET', KEYS[1], 'version', 'info', 'evaluation')
return {'ok', state[1], state[2], state[3], put}
"""

# A checkpoint's reading, put back as the shared state; the kind of the message (1) tells the
# other nodes to take it even though its version may be lower than theirs. KEYS: hash, the
# states channel. ARGV: version, info, evaluation, node, name.
RESTORE = """
redis.call('HSET', KEYS[1], 'version', ARGV[1], 'info', ARGV[2], 'evaluation', ARGV[3],
           'node', ARGV[4])
redis.call('PUBLISH', KEYS[2],
           cjson.encode({tonumber(ARGV[4]), 1, ARGV[5], tonumber(ARGV[1]), ARGV[2], ARGV[3]}))
return 1
"""

# Start the namespace clean: delete every memory and both name sets, raise the epoch, and
# tell every node. KEYS: epoch, shared names, local names, then the memories. ARGV: channel.
DROP = """
for i = 2, #KEYS do redis.call('DEL', KEYS[i]) end
local epoch = redis.call('INCR', KEYS[1])
redis.call('PUBLISH', ARGV[1], epoch)
return epoch
"""

NAMES = ("join", "floor", "create", "claim_local", "write", "republish", "restore", "drop")
"""Every script a store runs, by the name it calls it."""


def register(client: Any) -> dict[str, Any]:
    """Each script registered with ``client`` (a ``redis.Redis``), by name."""
    return {name: client.register_script(globals()[name.upper()]) for name in NAMES}
