// An OPC UA client that is not asyncua (node-opcua), for tests/test_opcua_nodeopcua.py.
// node cnc_client.mjs ENDPOINT AXIS: browses the controller by the OPC 40502 types, reads
// every axis's ActPos units and range, subscribes to AXIS's ActPos for a while, calls Stop
// and waits for the controller to leave "running"; prints one JSON document on stdout.
// Every wait is bounded; any failure exits 1 with the reason on stderr.
import {
  OPCUAClient, AttributeIds, BrowseDirection, NodeClassMask, ClientSubscription, ClientMonitoredItem,
  TimestampsToReturn, resolveNodeId,
} from "node-opcua-client";

const [endpoint, watched] = process.argv.slice(2);
const OURS = "urn:wingalign:virtual-controller";
const CNC = "http://opcfoundation.org/UA/CNC";
const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function children(session, nodeId) {
  const r = await session.browse({ nodeId, browseDirection: BrowseDirection.Forward, referenceTypeId: "HierarchicalReferences",
                                   includeSubtypes: true, nodeClassMask: 0, resultMask: 63 });
  return r.references || [];
}

async function child(session, nodeId, ns, name) {
  const hit = (await children(session, nodeId)).find((c) => c.browseName.namespaceIndex === ns && c.browseName.name === name);
  if (!hit) throw new Error(`${nodeId.toString()}: no child ${ns}:${name}`);
  return hit.nodeId;
}

async function typeOf(session, nodeId) {
  const r = await session.browse({ nodeId, browseDirection: BrowseDirection.Forward, referenceTypeId: "HasTypeDefinition",
                                   includeSubtypes: false, nodeClassMask: 0, resultMask: 63 });
  const t = r.references[0].nodeId;
  const bn = (await session.read({ nodeId: t, attributeId: AttributeIds.BrowseName })).value.value;
  return { ns: bn.namespaceIndex, name: bn.name };
}

async function value(session, nodeId) {
  return (await session.read({ nodeId, attributeId: AttributeIds.Value })).value.value;
}

async function main() {
  const client = OPCUAClient.create({ endpointMustExist: false, connectionStrategy: { maxRetry: 3, initialDelay: 200, maxDelay: 2000 },
                                      requestedSessionTimeout: 60000 });
  const timer = setTimeout(() => { console.error("timed out"); process.exit(1); }, 90000);
  await client.connect(endpoint);
  const session = await client.createSession();
  const nsArray = await session.readNamespaceArray();
  const ours = nsArray.indexOf(OURS), cnc = nsArray.indexOf(CNC);
  if (ours < 0 || cnc < 0) throw new Error(`namespaces ${OURS} / ${CNC} not in ${JSON.stringify(nsArray)}`);
  const iface = await child(session, resolveNodeId("ObjectsFolder"), ours, "CncInterface");
  const axl = await child(session, iface, cnc, "CncAxisList");
  const out = { namespaces: { ours, cnc }, interface: await typeOf(session, iface), axis_list: await typeOf(session, axl), axes: {} };
  out.vendor = await value(session, await child(session, iface, cnc, "VendorName"));
  let watchedPos = null;
  for (const ax of await children(session, axl)) {
    if (ax.nodeClass !== 1 || ax.browseName.namespaceIndex !== ours) continue; // objects of ours: the axes
    const name = ax.browseName.name;
    const pos = await child(session, await child(session, ax.nodeId, cnc, "PosDirect"), cnc, "ActPos");
    const eu = await value(session, await child(session, pos, 0, "EngineeringUnits"));
    const range = await value(session, await child(session, pos, 0, "EURange"));
    const torque = await child(session, ax.nodeId, cnc, "ActTorque");
    const teu = await value(session, await child(session, torque, 0, "EngineeringUnits"));
    out.axes[name] = { type: await typeOf(session, ax.nodeId), act_pos: await value(session, pos),
                       unit: { namespace: eu.namespaceUri, id: eu.unitId, symbol: eu.displayName.text },
                       range: [range.low, range.high], torque_unit: teu.unitId,
                       status: await value(session, await child(session, ax.nodeId, cnc, "ActStatus")) };
    if (name === watched) watchedPos = pos;
  }
  if (!watchedPos) throw new Error(`no axis ${watched}`);
  const sub = ClientSubscription.create(session, { requestedPublishingInterval: 100, requestedMaxKeepAliveCount: 20,
                                                   requestedLifetimeCount: 200, maxNotificationsPerPublish: 100, publishingEnabled: true, priority: 1 });
  const seen = [];
  const item = ClientMonitoredItem.create(sub, { nodeId: watchedPos, attributeId: AttributeIds.Value },
                                          { samplingInterval: 50, discardOldest: true, queueSize: 20 }, TimestampsToReturn.Both);
  item.on("changed", (dv) => seen.push(dv.value.value));
  for (let i = 0; i < 60 && new Set(seen).size < 5; i++) await sleep(100);
  const state = await child(session, iface, ours, "State");
  out.state_before_stop = await value(session, state);
  const stop = await child(session, iface, ours, "Stop");
  const res = await session.call({ objectId: iface, methodId: stop, inputArguments: [] });
  out.stop = { status: res.statusCode.name, answer: res.outputArguments.map((v) => v.value) };
  for (let i = 0; i < 100; i++) {
    out.state_after_stop = await value(session, state);
    if (out.state_after_stop !== "running" && out.state_after_stop !== "stopping") break;
    await sleep(100);
  }
  out.stop_reason = await value(session, await child(session, iface, ours, "StopReason"));
  const n = seen.length;
  await sleep(500);
  out.subscribed = seen;
  out.settled = seen.length - n <= 2; // the axes have stopped: hardly any new value after the stop
  await sub.terminate();
  await session.close();
  await client.disconnect();
  clearTimeout(timer);
  process.stdout.write(JSON.stringify(out) + "\n");
}

main().catch((e) => { console.error(e && e.stack ? e.stack : String(e)); process.exit(1); });
