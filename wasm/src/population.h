// Every object in a world, by kind, with lookup by id for contact handling.
#pragma once
#include <algorithm>
#include <memory>
#include <unordered_map>
#include <vector>

#include "agar.h"
#include "amoeba.h"
#include "bacterium.h"
#include "platelet.h"
#include "rigid_cell.h"
#include "wanderer.h"

namespace phago {

struct Population {
  std::vector<std::unique_ptr<Amoeba>> amoebas;
  std::vector<std::unique_ptr<Platelet>> platelets;
  std::vector<std::unique_ptr<Agar>> agar;
  std::vector<std::unique_ptr<RigidCell>> rigidCells;
  std::vector<std::unique_ptr<Bacterium>> bacteria;
  std::unordered_map<uint32_t, Wanderer> wanderers; // by object id: the AI of each non-player cell

  Amoeba* amoeba(uint32_t id) const { return find(amoebas, id); }
  Agar* agarById(uint32_t id) const { return find(agar, id); }
  RigidCell* rigidCell(uint32_t id) const { return find(rigidCells, id); }
  Bacterium* bacterium(uint32_t id) const { return find(bacteria, id); }

  template <typename T>
  void remove(std::vector<std::unique_ptr<T>>& list, uint32_t id) {
    auto it = std::find_if(list.begin(), list.end(), [id](const auto& o) { return o->id() == id; });
    if (it != list.end()) list.erase(it);
    wanderers.erase(id);
  }

private:
  template <typename T>
  static T* find(const std::vector<std::unique_ptr<T>>& list, uint32_t id) {
    // Ids are handed out in creation order and lists keep it, so a binary search finds them.
    auto it = std::lower_bound(list.begin(), list.end(), id, [](const auto& o, uint32_t v) { return o->id() < v; });
    return it != list.end() && (*it)->id() == id ? it->get() : nullptr;
  }
};

} // namespace phago
