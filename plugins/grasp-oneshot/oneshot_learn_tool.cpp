// gaze-oneshot-learn: learns a grasp model ("gaze.grasp-model/1") from a demonstration file
// ("gaze.grasp-demo/1"); scripts/learn_grasp_models.py runs it over data/grasp-models/demos/.
//
//   gaze-oneshot-learn DEMO.json MODEL.json [--hand HAND.json]
#include "core/common/error.h"
#include "plugins/grasp-oneshot/demonstration.h"

#include <cstdio>
#include <cstring>
#include <exception>
#include <string>

int main(int argc, char **argv) {
   std::string demo_path, model_path, hand_path = GAZE_ONESHOT_HANDS_DIR "/dlr_hit2_like.json";
   for (int i = 1; i < argc; ++i) {
      if (std::strcmp(argv[i], "--hand") == 0 && i + 1 < argc) {
         hand_path = argv[++i];
      } else if (demo_path.empty()) {
         demo_path = argv[i];
      } else if (model_path.empty()) {
         model_path = argv[i];
      } else {
         std::fprintf(stderr, "usage: gaze-oneshot-learn DEMO.json MODEL.json [--hand HAND.json]\n");
         return 2;
      }
   }
   if (model_path.empty()) {
      std::fprintf(stderr, "usage: gaze-oneshot-learn DEMO.json MODEL.json [--hand HAND.json]\n");
      return 2;
   }
   try {
      const gaze::HandModel hand = gaze::HandModel::load(hand_path);
      const gaze::oneshot::DemonstrationFile demo = gaze::oneshot::load_demonstration(demo_path);
      const std::vector<gaze::oneshot::FeaturePoint> cloud = gaze::oneshot::training_cloud(demo);
      const gaze::oneshot::GraspModel model =
          gaze::oneshot::learn_grasp_model(hand, cloud, demo.demonstration, demo.parameters);
      gaze::oneshot::save_grasp_model(model, model_path);
      std::printf("%s: grasp type \"%s\" from %zu training points; %zu links:", model_path.c_str(),
                  model.grasp_type.c_str(), cloud.size(), model.contacts.size());
      for (const auto &c : model.contacts) std::printf(" %s(%zu)", c.link_name.c_str(), c.kernels.size());
      std::printf("; excluded %zu\n", model.excluded_links.size());
      return 0;
   } catch (const std::exception &e) {
      std::fprintf(stderr, "gaze-oneshot-learn: %s\n", e.what());
      return 1;
   }
}
