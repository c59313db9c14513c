/*
 * Runs a triune network file (JSON, mode: dorer) through Klaus Dorer's kdo.ebn and prints,
 * for every decision, what kdo computed after each of its spreadings: each behavior's
 * activation, executability and per-goal activations, which behaviors ran, and each
 * resource's threshold. The values recorded in test_kdo.py come from this program, run
 * against kdolib (magmaOffenburg/magmaRelease, commit 98aedca); see README.md here.
 *
 * It is in kdo's package only to read its package-private parts; it reimplements nothing:
 * every number is kdo's own decide().
 */
package kdo.ebn;

import com.google.gson.Gson;
import com.google.gson.GsonBuilder;
import com.google.gson.JsonArray;
import com.google.gson.JsonElement;
import com.google.gson.JsonObject;
import java.io.FileReader;
import java.io.Reader;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.TreeSet;
import kdo.ebn.observation.IEbnObserver;

public class KdoReplay
{
	static final String NOT = "not ";

	static class Belief implements IResourceBelief
	{
		final String name;
		final float truth;
		final int amount;

		Belief(String name, float truth, int amount)
		{
			this.name = name;
			this.truth = truth;
			this.amount = amount;
		}

		public float getTruthValue() { return truth; }
		public String getName() { return name; }
		public int getAmountAvailable() { return amount; }
	}

	static class Action implements IEBNAction
	{
		final String name;
		boolean performed;

		Action(String name) { this.name = name; }
		public void perform() { performed = true; }
		public String getName() { return name; }
		public boolean isFinished() { return true; }
		public float getIntensity() { return 1f; }
		public void setIntensity(float intensity) {}
	}

	static String base(String name)
	{
		return name.startsWith(NOT) ? name.substring(NOT.length()).trim() : name;
	}

	static boolean negated(String name)
	{
		return name.startsWith(NOT) && !name.substring(NOT.length()).trim().isEmpty();
	}

	static List<String> names(JsonObject owner, String field)
	{
		List<String> out = new ArrayList<>();
		JsonElement value = owner.get(field);
		if (value == null) {
			return out;
		}
		if (value.isJsonArray()) {
			for (JsonElement e : value.getAsJsonArray()) {
				out.add(e.getAsString());
			}
		} else {
			out.addAll(value.getAsJsonObject().keySet());
		}
		return out;
	}

	static double expectation(JsonObject behavior, String field, String name)
	{
		JsonElement value = behavior.get(field);
		if (value != null && value.isJsonObject()) {
			return value.getAsJsonObject().get(name).getAsDouble();
		}
		return 1.0;
	}

	public static void main(String[] args) throws Exception
	{
		JsonObject file;
		try (Reader reader = new FileReader(args[0])) {
			file = new Gson().fromJson(reader, JsonObject.class);
		}
		int steps = Integer.parseInt(args[1]);
		ExtendedBehaviorNetwork ebn = new ExtendedBehaviorNetwork("replay", null);
		NetworkParams params = ebn.getNetworkParams();
		JsonObject given = file.has("parameters") ? file.getAsJsonObject("parameters") : new JsonObject();
		if (given.has("gamma")) params.setGamma(given.get("gamma").getAsDouble());
		if (given.has("delta")) params.setDelta(given.get("delta").getAsDouble());
		if (given.has("beta")) params.setBeta(given.get("beta").getAsDouble());
		if (given.has("theta")) params.setTheta(given.get("theta").getAsDouble());
		if (given.has("theta_reduction")) params.setThetaReduction(given.get("theta_reduction").getAsDouble());

		JsonObject state = file.has("state") ? file.getAsJsonObject("state") : new JsonObject();
		Map<String, PerceptionNode> perceptions = new LinkedHashMap<>();
		JsonArray behaviors = file.getAsJsonArray("behaviors");
		JsonObject goals = file.has("goals") ? file.getAsJsonObject("goals") : new JsonObject();
		TreeSet<String> goalNames = new TreeSet<>();
		goalNames.addAll(names(goals, "permanent"));
		goalNames.addAll(names(goals, "once_only"));
		goalNames.addAll(names(goals, "protected"));
		JsonObject importance = goals.has("importance") ? goals.getAsJsonObject("importance") : new JsonObject();
		JsonObject relevance = goals.has("relevance") ? goals.getAsJsonObject("relevance") : new JsonObject();
		List<String> mentioned = new ArrayList<>(goalNames);
		for (String g : relevance.keySet()) {
			mentioned.add(relevance.get(g).getAsString());
		}
		for (JsonElement e : behaviors) {
			JsonObject b = e.getAsJsonObject();
			mentioned.addAll(names(b, "preconditions"));
			mentioned.addAll(names(b, "add"));
			mentioned.addAll(names(b, "delete"));
		}
		for (String name : mentioned) {
			String p = base(name);
			if (!perceptions.containsKey(p)) {
				float truth = state.has(p) ? state.get(p).getAsFloat() : 0f;
				PerceptionNode node = new PerceptionNode(new Belief(p, truth, 0));
				perceptions.put(p, node);
				ebn.addPerception(node);
			}
		}
		List<Goal> goalList = new ArrayList<>();
		int index = 0;
		for (String name : goalNames) {
			Goal goal = new Goal(name, index++);
			goal.setGoalCondition(new Proposition(goal, perceptions.get(base(name)), negated(name)));
			if (importance.has(name)) {
				goal.setImportance(importance.get(name).getAsDouble());
			}
			if (relevance.has(name)) {
				String r = relevance.get(name).getAsString();
				goal.setRelevanceCondition(new Condition(new Proposition(goal, perceptions.get(base(r)), negated(r))));
			}
			ebn.addGoal(goal);
			goalList.add(goal);
		}
		Map<String, Resource> resources = new LinkedHashMap<>();
		JsonObject declared = file.has("resources") ? file.getAsJsonObject("resources") : new JsonObject();
		for (String name : declared.keySet()) {
			Resource resource = new Resource(new Belief(name, 1f, declared.get(name).getAsInt()));
			ebn.addResource(resource);
			resources.put(name, resource);
		}
		List<Competence> modules = new ArrayList<>();
		List<Action> actions = new ArrayList<>();
		for (JsonElement e : behaviors) {
			JsonObject b = e.getAsJsonObject();
			String name = b.get("name").getAsString();
			Competence c = new Competence(name, goalList.size(), params);
			for (String p : names(b, "preconditions")) {
				c.addPrecondition(new Proposition(c, perceptions.get(base(p)), negated(p)));
			}
			for (String p : names(b, "add")) {
				c.addEffect(new Effect(c, perceptions.get(base(p)), negated(p), expectation(b, "add", p), null));
			}
			for (String p : names(b, "delete")) {
				c.addEffect(new Effect(c, perceptions.get(base(p)), !negated(p), expectation(b, "delete", p), null));
			}
			if (b.has("uses")) {
				JsonObject uses = b.getAsJsonObject("uses");
				for (String r : uses.keySet()) {
					c.addResource(new ResourceProposition(c, resources.get(r), uses.get(r).getAsInt()));
				}
			}
			Action action = new Action(name);
			c.addAction(action);
			actions.add(action);
			ebn.addCompetenceModule(c);
			modules.add(c);
		}

		List<Object> out = new ArrayList<>();
		List<Object> spreads = new ArrayList<>();
		boolean[] started = {false};
		ebn.observe().attach(new IEbnObserver() {
			public void structureChanged() {}

			public void valuesChanged()
			{
				if (!started[0]) {
					started[0] = true;  // decide() tells once before its first spreading
					return;
				}
				Map<String, Object> spread = new LinkedHashMap<>();
				Map<String, Object> activation = new LinkedHashMap<>();
				Map<String, Object> executability = new LinkedHashMap<>();
				Map<String, Object> tracks = new LinkedHashMap<>();
				List<String> ran = new ArrayList<>();
				for (int i = 0; i < modules.size(); i++) {
					Competence c = modules.get(i);
					activation.put(c.getName(), c.getActivation());
					executability.put(c.getName(), c.getExecutability());
					List<Double> perGoal = new ArrayList<>();
					for (int g = 0; g < goalList.size(); g++) {
						perGoal.add(c.getGoalTracking().getActivation(g));
					}
					tracks.put(c.getName(), perGoal);
					if (c.isExecuted()) {
						ran.add(c.getName());
					}
				}
				Map<String, Object> thresholds = new LinkedHashMap<>();
				for (Resource r : resources.values()) {
					thresholds.put(r.getName(), r.getActivation());
				}
				spread.put("activation", activation);
				spread.put("executability", executability);
				spread.put("tracks", tracks);
				spread.put("ran", ran);
				spread.put("thresholds", thresholds);
				spreads.add(spread);
			}
		});
		for (int step = 0; step < steps; step++) {
			started[0] = false;
			spreads.clear();
			boolean executed = ebn.decide();
			Map<String, Object> decision = new LinkedHashMap<>();
			decision.put("executed", executed);
			decision.put("spreads", new ArrayList<>(spreads));
			out.add(decision);
		}
		Gson gson = new GsonBuilder().serializeSpecialFloatingPointValues().create();
		System.out.println(gson.toJson(out));
	}
}
