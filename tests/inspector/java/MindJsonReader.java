// Reads a triune inspector's GET / with Gson into classes that declare the fields of CST's
// MindJson, MemoryJson and CodeletJson (br.unicamp.cst.io.rest, CST-Group/cst d1b727f) as
// those classes declare them, and prints what it found, one line each:
//   memory NAME I=... timestamp=... id=...      member CONTAINER NAME I=...
//   codelet NAME activation=... inputs=A,B outputs=C broadcast=D
// Usage: java -cp gson.jar:. MindJsonReader URL TOKEN
import com.google.gson.Gson;
import java.io.InputStream;
import java.net.HttpURLConnection;
import java.net.URL;
import java.nio.charset.StandardCharsets;
import java.util.ArrayList;
import java.util.List;

public class MindJsonReader {
    static class MindJson {
        public List<MemoryJson> memories = new ArrayList<MemoryJson>();
        public List<CodeletJson> codelets = new ArrayList<CodeletJson>();
    }

    static class MemoryJson {
        public Long timestamp;
        public volatile Double evaluation;
        public volatile Object I;
        public String name;
        public String group;
        public ArrayList<MemoryJson> memories;
        public Long id;
    }

    static class CodeletJson {
        private double activation;
        private long timestamp;
        private String name;
        private String group;
        private List<MemoryJson> broadcast = new ArrayList<MemoryJson>();
        private List<MemoryJson> inputs = new ArrayList<MemoryJson>();
        private List<MemoryJson> outputs = new ArrayList<MemoryJson>();
    }

    static String names(List<MemoryJson> memories) {
        List<String> out = new ArrayList<String>();
        for (MemoryJson m : memories) out.add(m.name);
        return String.join(",", out);
    }

    public static void main(String[] args) throws Exception {
        HttpURLConnection connection = (HttpURLConnection) new URL(args[0]).openConnection();
        connection.setRequestProperty("Authorization", "Bearer " + args[1]);
        String body;
        try (InputStream in = connection.getInputStream()) {
            body = new String(in.readAllBytes(), StandardCharsets.UTF_8);
        }
        MindJson mind = new Gson().fromJson(body, MindJson.class);
        Gson gson = new Gson();
        for (MemoryJson m : mind.memories) {
            System.out.println("memory " + m.name + " I=" + gson.toJson(m.I) + " timestamp="
                + m.timestamp + " id=" + m.id);
            if (m.memories != null) {
                for (MemoryJson member : m.memories) {
                    System.out.println("member " + m.name + " " + member.name + " I="
                        + gson.toJson(member.I));
                }
            }
        }
        for (CodeletJson c : mind.codelets) {
            System.out.println("codelet " + c.name + " activation=" + c.activation + " inputs="
                + names(c.inputs) + " outputs=" + names(c.outputs) + " broadcast="
                + names(c.broadcast));
        }
    }
}
